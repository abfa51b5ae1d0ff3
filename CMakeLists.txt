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
option(SPACECURVE_BUILD_EXAMPLES "Build the example programs samples/NN_*.cpp (run by the tests)" ON)
option(SPACECURVE_BUILD_RENDERER "Build spacecurve-render (VTK, X11), the pictures of render and plan --png" ON)
option(SPACECURVE_BUILD_BENCHMARKS "Build the benchmark programs (compare with PCL)" OFF)
option(SPACECURVE_SANITIZE "Build every target with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SPACECURVE_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only; implies SPACECURVE_SANITIZE)" OFF)
# Test data that is not in the repository (the mug scan, the mOSD scenes); tests skip where a file is absent.
set(SPACECURVE_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of the tests' external data")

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
# The PCL components the library uses; cmake/spacecurveConfig.cmake.in finds the same for consumers.
set(SPACECURVE_PCL_COMPONENTS common io filters)
find_package(PCL 1.12 REQUIRED COMPONENTS ${SPACECURVE_PCL_COMPONENTS})
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)  # spacecurve --config (tools/ only)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CGAL 5 REQUIRED)
# octomap-config.cmake defines the imported targets octomap and octomath (and OCTOMAP_INCLUDE_DIRS).
find_package(octomap REQUIRED)
# The robot models: KDL's numerical inverse kinematics, URDF files read by urdfdom (kdl_parser's catkin-made
# CMake config would pull in ROS; the URDF's tree is walked by robot/src/urdf_robot.cpp instead).
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)

# One place sets the warnings of every target.
function(spacecurve_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(SPACECURVE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One static library per module, spacecurve_<module> (alias spacecurve::<module>), linked to the modules
# below it only: a module's headers are visible to the modules that declare it, so an include of a higher
# module is a build error (tests/CMakeLists.txt builds such back edges and expects them to fail). The layers,
# lowest first; docs/design.md draws the same graph.
#   common < io < curves < fitting < filters < poses < surface (CGAL), clearance (OctoMap), robot (KDL) < writers
#   < planner
#   < render (the VTK-free view choice; the VTK renderer, render/CMakeLists.txt, is the programs' library)
# spacecurve_module(<name> SOURCES ... [MODULES <lower modules>] [PUBLIC <libs>] [PRIVATE <libs>]
#                   [PCL <PCL components>] [PACKAGES <find_dependency arguments, one string each>])
# PCL and PACKAGES are what a consumer's find_package(spacecurve COMPONENTS <name>) has to find
# (cmake/spacecurveConfig.cmake.in); the library is static, so PRIVATE link dependencies count too.
set(SPACECURVE_MODULES "")
function(spacecurve_module name)
  cmake_parse_arguments(M "" "" "SOURCES;MODULES;PUBLIC;PRIVATE;PCL;PACKAGES" ${ARGN})
  add_library(spacecurve_${name} STATIC ${M_SOURCES})
  add_library(spacecurve::${name} ALIAS spacecurve_${name})
  set_target_properties(spacecurve_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(spacecurve_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/${name}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(spacecurve_${name} PRIVATE ${PROJECT_SOURCE_DIR}/${name}/src)
  set(pcl_libraries "")
  foreach(component ${M_PCL})
    string(TOUPPER ${component} upper)
    list(APPEND pcl_libraries ${PCL_${upper}_LIBRARIES})
  endforeach()
  list(TRANSFORM M_MODULES PREPEND spacecurve_ OUTPUT_VARIABLE lower)
  target_link_libraries(spacecurve_${name} PUBLIC ${lower} ${M_PUBLIC} ${pcl_libraries} PRIVATE ${M_PRIVATE})
  spacecurve_warnings(spacecurve_${name})
  if(SPACECURVE_BUILD_FUZZERS)
    target_compile_options(spacecurve_${name} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  set(SPACECURVE_MODULES ${SPACECURVE_MODULES} ${name} PARENT_SCOPE)
  set(SPACECURVE_MODULE_${name}_MODULES "${M_MODULES}" PARENT_SCOPE)
  set(SPACECURVE_MODULE_${name}_PCL "${M_PCL}" PARENT_SCOPE)
  set(SPACECURVE_MODULE_${name}_PACKAGES "${M_PACKAGES}" PARENT_SCOPE)
endfunction()
include(GNUInstallDirs)
# The version header, generated into the build tree and installed with the other headers.
set(SPACECURVE_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${SPACECURVE_GENERATED_INCLUDE_DIR}/spacecurve/version.h @ONLY)

spacecurve_module(common
  SOURCES common/src/kd_tree.cpp common/src/progress_bar.cpp common/src/point_grid.cpp
  common/src/memory_policy.cpp
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PCL common
  PACKAGES "Eigen3 3.3 NO_MODULE" "OpenMP COMPONENTS CXX")
# PCL's headers are not ours to warn about. PCL's imported targets (pcl_common, ...) carry its include dirs
# and definitions, so the installed package need not name them.
target_include_directories(spacecurve_common SYSTEM PUBLIC "$<BUILD_INTERFACE:${PCL_INCLUDE_DIRS}>")
target_include_directories(spacecurve_common SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_include_directories(spacecurve_common PUBLIC $<BUILD_INTERFACE:${SPACECURVE_GENERATED_INCLUDE_DIR}>)

# PCL's I/O (libpcl_io, which pulls in VTK, OpenNI, libusb, ...) is io/src/pcl_io.h's one function pclIo():
# linked in for every user of spacecurve::io (spacecurve_io_pcl), dlopen-ed by the command line, whose
# target sets SPACECURVE_PCL_IO_DLOPEN (tools/CMakeLists.txt, io/src/pcl_io_loader.cpp).
set(SPACECURVE_PCL_IO_SOURCES io/src/pcl_point_reader.cpp io/src/pcl_point_table.cpp)
spacecurve_module(io
  SOURCES io/src/atomic_file.cpp io/src/input_file.cpp io/src/signal_cleanup.cpp io/src/point_reader.cpp
          io/src/mapped_file.cpp io/src/text_point_reader.cpp io/src/pcd_fast_reader.cpp io/src/pcl_header_check.cpp
          io/src/point_writer.cpp io/src/point_table.cpp io/src/point_table_writers.cpp
  MODULES common PRIVATE fmt::fmt PACKAGES "fmt")
set(SPACECURVE_MODULE_io_PCL common io)  # for spacecurve_io_pcl, below
add_library(spacecurve_io_pcl STATIC ${SPACECURVE_PCL_IO_SOURCES} io/src/pcl_io_linked.cpp)
set_target_properties(spacecurve_io_pcl PROPERTIES EXPORT_NAME io_pcl)
target_include_directories(spacecurve_io_pcl PRIVATE ${PROJECT_SOURCE_DIR}/io/include ${PROJECT_SOURCE_DIR}/io/src)
target_link_libraries(spacecurve_io_pcl PRIVATE spacecurve_common ${PCL_IO_LIBRARIES})
spacecurve_warnings(spacecurve_io_pcl)
target_link_libraries(spacecurve_io INTERFACE
  "$<BUILD_INTERFACE:$<$<NOT:$<BOOL:$<TARGET_PROPERTY:SPACECURVE_PCL_IO_DLOPEN>>>:spacecurve_io_pcl>>"
  "$<INSTALL_INTERFACE:spacecurve::io_pcl>")

spacecurve_module(curves
  SOURCES curves/src/cubic_spline3.cpp curves/src/angle_ordering.cpp curves/src/curve_sampler.cpp
          curves/src/curve_ordering.cpp curves/src/gap_evidence.cpp curves/src/spike_filter.cpp
          curves/src/morton_knn.cpp curves/src/spline_fitting.cpp curves/src/path_spline.cpp
          curves/src/sampling_adequacy.cpp curves/src/helix_ordering.cpp curves/src/tangent_noise.cpp
          curves/src/curves_instantiate.cpp
  MODULES common PRIVATE fmt::fmt PACKAGES "fmt")
spacecurve_module(fitting
  SOURCES fitting/src/noise_estimate.cpp fitting/src/cylinder_fit.cpp fitting/src/cylinder_extraction.cpp
          fitting/src/cylinder_hypotheses.cpp fitting/src/cylinder_patch.cpp fitting/src/cylinder_scan.cpp
          fitting/src/cylinder_refinement.cpp fitting/src/plane_removal.cpp fitting/src/fitting_instantiate.cpp
  MODULES common curves)
# The circle scoring loop takes std::sqrt of sums of squares (never negative): without errno, the
# compiler vectorises it. sqrt stays correctly rounded, so results do not change.
set_source_files_properties(fitting/src/cylinder_hypotheses.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
spacecurve_module(filters
  SOURCES filters/src/merge_duplicates.cpp filters/src/grid_thinning.cpp filters/src/radial_outlier_rule.cpp
          filters/src/filters_instantiate.cpp
  MODULES common fitting PCL filters)
spacecurve_module(poses
  SOURCES poses/src/normal_source.cpp poses/src/tangent.cpp poses/src/frame.cpp poses/src/pose_estimation.cpp
          poses/src/units.cpp poses/src/tool_frame.cpp poses/src/euler_zyx.cpp poses/src/rotation_vector.cpp
          poses/src/tool_path.cpp poses/src/free_tool_axis.cpp poses/src/approach_retract.cpp poses/src/loop_closing.cpp poses/src/block_time.cpp poses/src/timing.cpp poses/src/sharp_turns.cpp
          poses/src/poses_instantiate.cpp
  MODULES common curves fitting PRIVATE fmt::fmt PACKAGES "fmt")
target_include_directories(spacecurve_poses SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
# The components a consumer can leave out: CGAL's surface normals, OctoMap's clearance check.
spacecurve_module(surface SOURCES surface/src/surface_normal.cpp MODULES common poses PRIVATE CGAL::CGAL
                  PACKAGES "CGAL 5")
spacecurve_module(clearance
  SOURCES clearance/src/occupancy_octree.cpp clearance/src/clearance_check.cpp clearance/src/octree_file.cpp
  MODULES common io poses PRIVATE octomap octomath PACKAGES "octomap")
target_include_directories(spacecurve_clearance SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
# The robot stage: models, inverse kinematics, the joint path search (KDL and urdfdom in its sources only).
spacecurve_module(robot
  SOURCES robot/src/robot_model.cpp robot/src/inverse_kinematics.cpp robot/src/ur_kinematics.cpp
          robot/src/kuka_kr6.cpp robot/src/spherical_wrist_kinematics.cpp robot/src/urdf_robot.cpp
          robot/src/joint_path.cpp robot/src/robot_check.cpp
  MODULES common poses
  PRIVATE ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model console_bridge::console_bridge
  PACKAGES "orocos_kdl" "urdfdom" "console_bridge")
target_include_directories(spacecurve_robot SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
# The pose files and robot programs (CSV, JSON, PCD, PLY, KRL, RAPID, URScript).
spacecurve_module(writers
  SOURCES writers/src/pose_csv.cpp writers/src/pose_csv_reader.cpp writers/src/pose_writer.cpp
          writers/src/pose_csv_writer.cpp writers/src/pose_json_writer.cpp writers/src/pose_pcd_writer.cpp
          writers/src/pose_ply_writer.cpp writers/src/pose_krl_writer.cpp writers/src/pose_rapid_writer.cpp
          writers/src/pose_urscript_writer.cpp writers/src/program_names.cpp
          writers/src/program_parts.cpp
          writers/src/robot_frames.cpp writers/src/process_switches.cpp
  MODULES common io poses PRIVATE nlohmann_json::nlohmann_json fmt::fmt PACKAGES "nlohmann_json 3" "fmt")
spacecurve_module(planner
  SOURCES planner/src/planner.cpp planner/src/stage_configs.cpp planner/src/fit_stage.cpp
          planner/src/clean_stage.cpp planner/src/order_stage.cpp planner/src/spline_stage.cpp
          planner/src/pose_stage.cpp planner/src/report_stage.cpp planner/src/tool_path_stage.cpp
          planner/src/plan_report_json.cpp
  MODULES common io curves fitting filters poses surface clearance robot
  PRIVATE nlohmann_json::nlohmann_json PACKAGES "nlohmann_json 3")
spacecurve_module(render
  SOURCES render/src/render_config.cpp render/src/path_scene.cpp render/src/visible_targets.cpp
  MODULES common io poses)

# spacecurve::spacecurve, the whole library (every module above; no VTK): what most applications link.
add_library(spacecurve INTERFACE)
add_library(spacecurve::spacecurve ALIAS spacecurve)
list(TRANSFORM SPACECURVE_MODULES PREPEND spacecurve_ OUTPUT_VARIABLE spacecurve_module_targets)
target_link_libraries(spacecurve INTERFACE ${spacecurve_module_targets})
include(cmake/spacecurve_package.cmake)
if(SPACECURVE_BUILD_FUZZERS)
  # Coverage instrumentation for the fuzzers; the sanitizer runtime provides its hooks for the tests too.
  target_compile_options(spacecurve_io_pcl PRIVATE -fsanitize=fuzzer-no-link)
endif()

# VTK (off-screen pictures) only in spacecurve_render_vtk and the spacecurve-render program; without them
# `render` and `plan --png` fail with one line naming the missing program, everything else works.
if(SPACECURVE_BUILD_RENDERER)
  add_subdirectory(render)
endif()
add_subdirectory(tools)
if(SPACECURVE_BUILD_BENCHMARKS)
  add_subdirectory(tools/bench)
endif()

# API documentation (optional): `cmake --build build --target doc` when doxygen is installed.
include(cmake/spacecurve_docs.cmake)
if(SPACECURVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPACECURVE_BUILD_EXAMPLES)
  add_subdirectory(samples)
endif()
if(SPACECURVE_BUILD_FUZZERS OR SPACECURVE_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
