find_package(PCL 1.12 REQUIRED COMPONENTS common features search kdtree segmentation sample_consensus)
add_executable(bench_fit_cylinder bench_fit_cylinder.cpp)
target_link_libraries(bench_fit_cylinder PRIVATE spacecurve::spacecurve ${PCL_LIBRARIES})
spacecurve_warnings(bench_fit_cylinder)
