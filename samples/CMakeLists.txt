# The example programs (samples/NN_*.cpp), each run by ctest with its output checked against known values;
# PASS_REGULAR_EXPRESSION replaces the exit-status check, so each run also prints a marker only when it exits 0.
function(spacecurve_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE spacecurve::spacecurve)
  spacecurve_warnings(${name})
endfunction()

spacecurve_example(00_quick_start)  # the README's C++ example, verbatim (tests/docs/check_docs.py)
spacecurve_example(01_fit_cylinder)
spacecurve_example(02_order_and_spline)
spacecurve_example(03_poses_on_a_surface)
spacecurve_example(04_full_pipeline)

if(SPACECURVE_BUILD_TESTS)
  set(samples ${CMAKE_CURRENT_SOURCE_DIR})
  # The README's example: Table 1 from the source tree (it reads samples/seed_table1.tsv relative to it).
  add_test(NAME example_00_quick_start COMMAND sh -c "\"$<TARGET_FILE:00_quick_start>\" && echo example-exited-0"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_00_quick_start PROPERTIES PASS_REGULAR_EXPRESSION
    "first p: +23\\.67[0-9]* +-39\\.03[0-9]* +-66\\.89[0-9]*, b: +0\\.51[0-9]* +-0\\.85[0-9]* .*52 targets, 520 poses.*example-exited-0")
  # The mug seen from the camera: its outer wall, radius 0.0414 m (0.0389 before, a fit of the wall and the
  # inside seen through the opening; tests/fitting/test_mug_scene.cpp holds both). The
  # scan is not in the repository: read from SPACECURVE_DATA_DIR (../shared/data beside the source tree),
  # skipped (77) where absent.
  set(mug ${SPACECURVE_DATA_DIR}/table_scene_mug_stereo_textured.pcd)
  add_test(NAME example_01_fit_cylinder COMMAND sh -c
    "if [ ! -f '${mug}' ]; then echo 'skipped: ${mug} is absent (PCL publishes it as test/table_scene_mug_stereo_textured.pcd in PointCloudLibrary/pcl)'; exit 77; fi; \"$<TARGET_FILE:01_fit_cylinder>\" '${mug}' && echo example-exited-0")
  set_tests_properties(example_01_fit_cylinder PROPERTIES SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION
    "points 307200, planes removed 2, cylinder radius 0\\.04(0[8-9]|1[0-8]) m.*example-exited-0")
  # Table 1: 62 points, the 1 outlier, 9 duplicate pairs, 52 targets on a closed curve (the paper's data).
  add_test(NAME example_02_order_and_spline COMMAND sh -c "\"$<TARGET_FILE:02_order_and_spline>\" ${samples}/seed_table1.tsv && echo example-exited-0")
  set_tests_properties(example_02_order_and_spline PROPERTIES PASS_REGULAR_EXPRESSION
    "62 points, 1 outlier\\(s\\), 9 duplicate\\(s\\) merged, 52 targets, closed, spline length 459\\.[0-9].*example-exited-0")
  # The dome: every b within 0.5 degrees of the sphere's true normal p / |p|.
  add_test(NAME example_03_poses_on_a_surface COMMAND sh -c "\"$<TARGET_FILE:03_poses_on_a_surface>\" && echo example-exited-0")
  set_tests_properties(example_03_poses_on_a_surface PROPERTIES PASS_REGULAR_EXPRESSION
    "24 targets, closed, 240 poses, normal: surface, normal error mean 0\\.[0-9]+ deg, max 0\\.[0-4][0-9]* deg.*example-exited-0")
  # Table 1 planned: 52 targets, closed, 520 poses (10 per interval, the paper's), arc length of the
  # regression report samples/expected/seed_table1_robust.report.json (459.40).
  add_test(NAME example_04_full_pipeline COMMAND sh -c "\"$<TARGET_FILE:04_full_pipeline>\" ${samples}/seed_table1.tsv && echo example-exited-0")
  set_tests_properties(example_04_full_pipeline PROPERTIES PASS_REGULAR_EXPRESSION
    "62 points, 52 targets, closed, 520 poses, arc length 457\\.27.*example-exited-0")
endif()
