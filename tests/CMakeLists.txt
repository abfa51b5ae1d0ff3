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
    SPACECURVE_CLI="$<TARGET_FILE:spacecurve_cli>")
  spacecurve_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

spacecurve_test(test_io
  io/test_text_point_reader.cpp
  io/test_pcl_point_reader.cpp
  io/test_atomic_file.cpp
  io/test_pose_csv.cpp)
spacecurve_test(test_filters
  filters/test_merge_duplicates.cpp
  filters/test_duplicate_merge.cpp
  filters/test_radial_outlier_rule.cpp)
spacecurve_test(test_fitting
  fitting/test_cylinder_fit.cpp
  fitting/test_cylinder_segmentation.cpp
  fitting/test_mug_scene.cpp)
find_package(PCL 1.12 REQUIRED COMPONENTS segmentation)
target_link_libraries(test_fitting PRIVATE ${PCL_SEGMENTATION_LIBRARIES})
spacecurve_test(test_curves
  curves/test_spline_fitting.cpp
  curves/test_angle_ordering.cpp
  curves/test_curve_ordering.cpp
  curves/test_curve_sampler.cpp)
spacecurve_test(test_poses
  poses/test_normal_source.cpp
  poses/test_frame.cpp
  poses/test_pose_estimation.cpp
  poses/test_surface_normal.cpp)
spacecurve_test(test_planner
  planner/test_paper_method.cpp
  planner/test_seed_table1.cpp
  planner/test_robust_method.cpp
  planner/test_general_curves.cpp
  planner/test_surface_method.cpp
  planner/test_fuzz_regressions.cpp)
spacecurve_test(test_cli
  cli/test_cli.cpp
  cli/test_bad_input_matrix.cpp
  cli/test_determinism.cpp)
add_dependencies(test_cli spacecurve_cli)
target_link_libraries(test_planner PRIVATE nlohmann_json::nlohmann_json)
