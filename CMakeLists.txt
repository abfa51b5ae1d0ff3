cmake_minimum_required(VERSION 3.16)
# C is enabled because PCL's config (through VTK::mpi) needs MPI::MPI_C.
project(spacecurve VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPACECURVE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(SPACECURVE_BUILD_TESTS "Build the gtest suite" ON)
option(SPACECURVE_BUILD_BENCHMARKS "Build the benchmark programs (compare with PCL)" OFF)
option(SPACECURVE_SANITIZE "Build every target with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SPACECURVE_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only; implies SPACECURVE_SANITIZE)" OFF)

# One sanitizer tree serves both the ASan+UBSan test suite and the fuzz targets (scripts/sanitize.sh).
if(SPACECURVE_SANITIZE OR SPACECURVE_BUILD_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_program(SPACECURVE_CCACHE ccache)
if(SPACECURVE_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SPACECURVE_CCACHE})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.12 REQUIRED COMPONENTS common io filters)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CGAL 5 REQUIRED)

# One place sets the warnings of every target.
function(spacecurve_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(SPACECURVE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

set(SPACECURVE_MODULES common io filters fitting curves poses planner)
add_library(spacecurve
  common/src/kd_tree.cpp
  io/src/atomic_file.cpp
  io/src/point_reader.cpp
  io/src/text_point_reader.cpp
  io/src/pcl_point_reader.cpp
  io/src/pcl_header_check.cpp
  io/src/pose_csv.cpp
  filters/src/merge_duplicates.cpp
  filters/src/radial_outlier_rule.cpp
  filters/src/filters_instantiate.cpp
  fitting/src/spline_fitting.cpp
  fitting/src/cylinder_fit.cpp
  fitting/src/cylinder_hypotheses.cpp
  fitting/src/cylinder_refinement.cpp
  fitting/src/plane_removal.cpp
  fitting/src/fitting_instantiate.cpp
  curves/src/cubic_spline3.cpp
  curves/src/angle_ordering.cpp
  curves/src/curve_sampler.cpp
  curves/src/curve_ordering.cpp
  curves/src/curves_instantiate.cpp
  poses/src/normal_source.cpp
  poses/src/tangent.cpp
  poses/src/frame.cpp
  poses/src/pose_estimation.cpp
  poses/src/surface_normal.cpp
  planner/src/planner.cpp
  planner/src/plan_report_json.cpp
)
add_library(spacecurve::spacecurve ALIAS spacecurve)
foreach(module ${SPACECURVE_MODULES})
  target_include_directories(spacecurve PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${module}/include>)
endforeach()
# PCL's headers are not ours to warn about.
target_include_directories(spacecurve SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_include_directories(spacecurve SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_compile_definitions(spacecurve PUBLIC ${PCL_DEFINITIONS})
target_link_libraries(spacecurve PUBLIC Eigen3::Eigen ${PCL_LIBRARIES} OpenMP::OpenMP_CXX PRIVATE nlohmann_json::nlohmann_json CGAL::CGAL)
spacecurve_warnings(spacecurve)
if(SPACECURVE_BUILD_FUZZERS)
  # Coverage instrumentation for the fuzzers; the sanitizer runtime provides its hooks for the tests too.
  target_compile_options(spacecurve PRIVATE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(tools)
if(SPACECURVE_BUILD_BENCHMARKS)
  add_subdirectory(tools/bench)
endif()

if(SPACECURVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPACECURVE_BUILD_FUZZERS OR SPACECURVE_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
