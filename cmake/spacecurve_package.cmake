# Install rules and the CMake package: `find_package(spacecurve 0.1 REQUIRED)` gives spacecurve::spacecurve.
# Included from the top-level CMakeLists.txt after the library is defined.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The version header, generated into the build tree and installed with the other headers.
set(SPACECURVE_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${SPACECURVE_GENERATED_INCLUDE_DIR}/spacecurve/version.h @ONLY)
target_include_directories(spacecurve PUBLIC
  $<BUILD_INTERFACE:${SPACECURVE_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(spacecurve_core PUBLIC $<BUILD_INTERFACE:${SPACECURVE_GENERATED_INCLUDE_DIR}>)

install(TARGETS spacecurve EXPORT spacecurveTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every module's public headers (<module>/include/spacecurve/<module>/..., impl/*.hpp included).
foreach(module ${SPACECURVE_MODULES})
  # path_renderer.h belongs to spacecurve_render (VTK), which is a program's library, not part of the package.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    PATTERN path_renderer.h EXCLUDE)
endforeach()
install(FILES ${SPACECURVE_GENERATED_INCLUDE_DIR}/spacecurve/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spacecurve)

set(SPACECURVE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/spacecurve)
install(EXPORT spacecurveTargets NAMESPACE spacecurve:: DESTINATION ${SPACECURVE_CMAKE_DIR})
string(REPLACE ";" " " SPACECURVE_PCL_COMPONENTS "${SPACECURVE_PCL_COMPONENTS}")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/spacecurveConfig.cmake.in
  ${PROJECT_BINARY_DIR}/spacecurveConfig.cmake
  INSTALL_DESTINATION ${SPACECURVE_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a minor release may change the API, so a request for 0.1 accepts 0.1.y only; from 1.0 on this
# becomes SameMajorVersion.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/spacecurveConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/spacecurveConfig.cmake ${PROJECT_BINARY_DIR}/spacecurveConfigVersion.cmake
  DESTINATION ${SPACECURVE_CMAKE_DIR})
