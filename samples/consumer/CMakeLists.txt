# An application outside the spacecurve tree, built against an installed spacecurve:
#   cmake -S samples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=<spacecurve's install prefix>
#   cmake --build consumer-build && consumer-build/consumer
cmake_minimum_required(VERSION 3.16)
# C is enabled because PCL's config (through VTK::mpi) needs MPI::MPI_C.
project(spacecurve_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(spacecurve 0.1 REQUIRED)
# The package also names the installed command line, e.g. for add_custom_command steps.
message(STATUS "spacecurve_EXECUTABLE=${spacecurve_EXECUTABLE}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE spacecurve::spacecurve)
