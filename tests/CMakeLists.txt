find_package(GTest REQUIRED)
include(GoogleTest)

set(SPACECURVE_SAMPLES_DIR ${PROJECT_SOURCE_DIR}/samples)

# One executable per module, one gtest file per class inside it.
function(spacecurve_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE spacecurve::spacecurve GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SPACECURVE_SAMPLES_DIR="${SPACECURVE_SAMPLES_DIR}"
    SPACECURVE_DATA_DIR="${SPACECURVE_DATA_DIR}"
    SPACECURVE_CLI="$<TARGET_FILE:spacecurve_cli>")
  spacecurve_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

spacecurve_test(test_io
  io/test_text_point_reader.cpp
  io/test_text_chunks.cpp
  io/test_pcl_point_reader.cpp
  io/test_pcd_fast_reader.cpp
  io/test_mapped_input_guard.cpp
  io/test_atomic_file.cpp
  io/test_input_file.cpp
  io/test_reader_limits.cpp
  io/test_point_writer.cpp
  io/test_pcl_conversions.cpp)
target_link_libraries(test_io PRIVATE nlohmann_json::nlohmann_json)
spacecurve_test(test_filters
  filters/test_merge_duplicates.cpp
  filters/test_grid_thinning.cpp
  filters/test_duplicate_merge.cpp
  filters/test_radial_outlier_rule.cpp)
spacecurve_test(test_fitting
  fitting/test_cylinder_fit.cpp
  fitting/test_cylinder_fit_scales.cpp
  fitting/test_cylinder_segmentation.cpp
  fitting/test_mug_scene.cpp
  fitting/test_fit_cylinders.cpp
  fitting/test_cup_and_stack.cpp)
find_package(PCL 1.12 REQUIRED COMPONENTS segmentation)
target_link_libraries(test_fitting PRIVATE ${PCL_SEGMENTATION_LIBRARIES})
# Issue 19 on the mOSD scenes, with the benchmark's scoring (tools/bench/osd_scenes.h); the data are read from
# the shared folder beside the checkout and the test skips where it is absent.
set(SPACECURVE_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data CACHE PATH "Shared test data (mOSD scenes)")
find_package(PCL 1.12 REQUIRED COMPONENTS io features)
spacecurve_test(test_fitting_osd fitting/test_osd_scenes.cpp ${PROJECT_SOURCE_DIR}/tools/bench/osd_scenes.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/osd_spacecurve.cpp)
target_include_directories(test_fitting_osd PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench)
target_compile_definitions(test_fitting_osd PRIVATE SPACECURVE_SHARED_DATA_DIR="${SPACECURVE_SHARED_DATA}")
target_link_libraries(test_fitting_osd PRIVATE ${PCL_IO_LIBRARIES} ${PCL_FEATURES_LIBRARIES})
if(SPACECURVE_SANITIZE OR SPACECURVE_BUILD_FUZZERS)
  target_compile_definitions(test_fitting_osd PRIVATE SPACECURVE_SANITIZED_BUILD)
endif()
spacecurve_test(test_curves
  curves/test_spline_fitting.cpp
  curves/test_angle_ordering.cpp
  curves/test_curve_ordering.cpp
  curves/test_morton_knn.cpp
  curves/test_smoothing_spline.cpp
  curves/test_curve_sampler.cpp
  curves/test_gap_evidence.cpp
  curves/test_curve_ordering_evidence.cpp
  curves/test_spike_filter.cpp
  curves/test_noise_estimate.cpp
  curves/test_smooth_for_noise.cpp
  curves/test_sampling_adequacy.cpp
  curves/test_helix_ordering.cpp
  curves/test_tangent_noise.cpp)
spacecurve_test(test_poses
  poses/test_normal_source.cpp
  poses/test_loop_closing.cpp
  poses/test_block_time.cpp
  poses/test_frame.cpp
  poses/test_pose_estimation.cpp
  poses/test_pose_estimation_estimator.cpp
  poses/test_euler_zyx.cpp
  poses/test_rotation_vector.cpp
  poses/test_tool_frame.cpp
  poses/test_timing.cpp
  poses/test_sharp_turns.cpp
  poses/test_approach_retract.cpp
  poses/test_free_tool_axis.cpp)
spacecurve_test(test_surface surface/test_surface_normal.cpp)
spacecurve_test(test_clearance clearance/test_octree_file.cpp clearance/test_clearance_check.cpp)
# test_octree_file writes .ot files of other tree types through OctoMap itself.
target_include_directories(test_clearance SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(test_clearance PRIVATE octomap octomath)
# Issue 18: the robot models (FK/IK round trips against the published tables), URDF files, the joint path.
spacecurve_test(test_robot robot/test_ur_kinematics.cpp robot/test_spherical_wrist.cpp robot/test_urdf_robot.cpp
                robot/test_joint_path.cpp robot/test_robot_plan.cpp robot/test_robot_check.cpp)
target_compile_definitions(test_robot PRIVATE SPACECURVE_ROBOT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/robot/data")
# Syntax checkers of the robot programs after public grammars of KRL, RAPID and URScript (issue 16), used by
# test_writers and test_cli.
add_library(spacecurve_program_syntax STATIC
  support/syntax_check.cpp
  support/krl_syntax.cpp
  support/rapid_syntax.cpp
  support/urscript_syntax.cpp)
target_include_directories(spacecurve_program_syntax PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
spacecurve_warnings(spacecurve_program_syntax)
spacecurve_test(test_writers writers/test_pose_csv.cpp writers/test_pose_writers.cpp
                writers/test_robot_frames.cpp writers/test_process_signal.cpp writers/test_program_syntax.cpp)
target_link_libraries(test_writers PRIVATE nlohmann_json::nlohmann_json spacecurve_program_syntax)
# The layout study of issue 14: seeded layouts with known truth and their judge (support/layout_*.h), shared
# by test_planner (the quick study) and the layout_study program (the full one, scripts/layout_study.sh).
add_library(spacecurve_layout_study STATIC
  support/curve_truth.cpp
  support/layout_cylinder_families.cpp
  support/layout_surface_families.cpp
  support/layout_generator.cpp
  support/layout_study.cpp
  support/study_summary.cpp)
target_link_libraries(spacecurve_layout_study PUBLIC spacecurve::spacecurve)
target_include_directories(spacecurve_layout_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
spacecurve_warnings(spacecurve_layout_study)
add_executable(layout_study study/layout_study_main.cpp study/layout_dump.cpp)
target_link_libraries(layout_study PRIVATE spacecurve_layout_study CLI11::CLI11)
spacecurve_warnings(layout_study)

spacecurve_test(test_planner
  planner/test_layout_generator.cpp
  planner/test_layout_study.cpp
  planner/test_paper_method.cpp
  planner/test_seed_table1.cpp
  planner/test_robust_method.cpp
  planner/test_general_curves.cpp
  planner/test_surface_method.cpp
  planner/test_clearance_stage.cpp
  planner/test_fuzz_regressions.cpp
  planner/test_dense_path.cpp
  planner/test_config_validation.cpp
  planner/test_library_plan.cpp)
add_dependencies(test_planner spacecurve_cli)  # test_library_plan compares with the command line's output
spacecurve_test(test_cli
  cli/test_cli.cpp
  cli/test_cli_convert.cpp
  cli/test_cli_convert_fields.cpp
  cli/test_cli_config.cpp
  cli/test_clearance_cli.cpp
  cli/test_bad_input_matrix.cpp
  cli/test_determinism.cpp
  cli/test_cli_dense.cpp cli/test_cli_pcl_io_module.cpp
  cli/test_option_checks.cpp
  cli/test_parameter_flags.cpp
  cli/test_outputs_and_signals.cpp
  cli/test_cli_sharp_turns.cpp
  cli/test_cli_programs.cpp
  cli/test_cli_robot.cpp
  cli/test_cli_viewpoint.cpp)
add_dependencies(test_cli spacecurve_cli)
# test_option_checks parses with the program's own CLI::App (tools/cli_app.h).
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json spacecurve_cli_options
                      spacecurve_program_syntax)
target_link_libraries(test_planner PRIVATE nlohmann_json::nlohmann_json spacecurve_layout_study)
# The quick layout study: 150 layouts (about 12 s of CPU in Release, 30 s at a load of 9 on 2 cores); fewer
# under the sanitizers.
if(SPACECURVE_SANITIZE OR SPACECURVE_BUILD_FUZZERS)
  target_compile_definitions(test_planner PRIVATE SPACECURVE_QUICK_STUDY_LAYOUTS=20 SPACECURVE_SANITIZED_BUILD)
else()
  target_compile_definitions(test_planner PRIVATE SPACECURVE_QUICK_STUDY_LAYOUTS=150)
endif()

add_subdirectory(layers)
add_subdirectory(hygiene)

# The CMake package: install into a temporary prefix, build and run samples/consumer/ against it. Not in
# the sanitizer tree: its library is instrumented, and a consumer built without the sanitizers cannot link it.
find_program(SPACECURVE_CONSUMER_LAUNCHER ccache)
if(NOT SPACECURVE_SANITIZE AND NOT SPACECURVE_BUILD_FUZZERS)
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer -DLAUNCHER=${SPACECURVE_CONSUMER_LAUNCHER}
          -DRENDERER=${SPACECURVE_BUILD_RENDERER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600)
endif()
# The docs against the tree: every file a doc names exists, README.md under 150 lines with the C++ example of
# samples/00_quick_start.cpp, no file citing the external design notes or the shared data folder (but the tests and benchmarks that read
# data there), every option of `spacecurve <command> --help` in docs/cli.md.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME doc_references
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:spacecurve_cli>)
set_tests_properties(doc_references PROPERTIES TIMEOUT 60)
# Issue 15: every function of the library and the command line at most 60 lines.
add_test(NAME function_length
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_function_length.py ${PROJECT_SOURCE_DIR})
set_tests_properties(function_length PROPERTIES TIMEOUT 60)
# Doxygen (optional package): no warning, no undocumented public member outside the headers still listed in
# tests/docs/undocumented_pending.txt. Writes the API documentation into the build tree (cmake/spacecurve_docs.cmake).
if(SPACECURVE_DOXYGEN)
  add_test(NAME doc_undocumented
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doxygen.py ${SPACECURVE_DOXYGEN}
            ${SPACECURVE_DOC_DIR}/Doxyfile ${SPACECURVE_DOC_DIR}/warnings.log
            ${CMAKE_CURRENT_SOURCE_DIR}/docs/undocumented_pending.txt)
  set_tests_properties(doc_undocumented PROPERTIES TIMEOUT 120)
endif()
spacecurve_test(test_common
  common/test_point_grid.cpp
  common/test_kd_tree.cpp
  common/test_progress_bar.cpp
  common/test_progress_cli.cpp
  common/test_no_precompile.cpp
  common/test_memory_policy.cpp)
target_link_libraries(test_common PRIVATE util)  # openpty
add_dependencies(test_common spacecurve_cli)
spacecurve_test(test_render
  render/test_render_config.cpp
  render/test_path_scene.cpp
  render/test_visible_targets.cpp
  render/test_pose_csv_reader.cpp)
# The pictures: `spacecurve render` runs spacecurve-render, which needs an X server. DISPLAY is emptied so
# that it starts its own Xvfb (package xvfb), the same on a desktop, a server and CI.
if(SPACECURVE_BUILD_RENDERER)
find_package(PNG REQUIRED)
add_executable(test_render_png render/test_render_png.cpp)
target_link_libraries(test_render_png PRIVATE GTest::gtest GTest::gtest_main PNG::PNG nlohmann_json::nlohmann_json)
target_include_directories(test_render_png PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_render_png PRIVATE
  SPACECURVE_SAMPLES_DIR="${SPACECURVE_SAMPLES_DIR}" SPACECURVE_CLI="$<TARGET_FILE:spacecurve_cli>")
spacecurve_warnings(test_render_png)
add_dependencies(test_render_png spacecurve_cli spacecurve_render_cli)
gtest_discover_tests(test_render_png DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "DISPLAY=")
endif()

