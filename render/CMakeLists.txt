# spacecurve_render: the only VTK code (off-screen rendering of a planned path to a PNG). The core library
# and the `spacecurve` program stay free of VTK's rendering libraries; `spacecurve-render` links this.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel RenderingCore
             RenderingOpenGL2 RenderingFreeType IOImage)
find_package(X11 REQUIRED)
add_library(spacecurve_render src/path_renderer.cpp src/x_display.cpp)
add_library(spacecurve::render ALIAS spacecurve_render)
target_link_libraries(spacecurve_render PUBLIC spacecurve::spacecurve PRIVATE ${VTK_LIBRARIES} X11::X11)
vtk_module_autoinit(TARGETS spacecurve_render MODULES ${VTK_LIBRARIES})
spacecurve_warnings(spacecurve_render)
