add_executable(spacecurve_cli spacecurve.cpp plan_command.cpp fit_cylinder_command.cpp cylinder_options.cpp convert_command.cpp yaml_config.cpp export_options.cpp
  clearance_options.cpp surface_fit_options.cpp error_line.cpp)
set_target_properties(spacecurve_cli PROPERTIES OUTPUT_NAME spacecurve)
target_link_libraries(spacecurve_cli PRIVATE spacecurve::spacecurve CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)
spacecurve_warnings(spacecurve_cli)
install(TARGETS spacecurve_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Pictures (`render`, `plan --png`) and --quiet: option parsing only, no VTK.
target_sources(spacecurve_cli PRIVATE render_options.cpp render_command.cpp render_launcher.cpp plan_png.cpp)

# The renderer is a program of its own so that `spacecurve` loads no VTK rendering library at start-up;
# `spacecurve render` and `plan --png` run it from the same folder.
add_executable(spacecurve_render_cli render_main.cpp render_options.cpp)
set_target_properties(spacecurve_render_cli PROPERTIES OUTPUT_NAME spacecurve-render)
target_link_libraries(spacecurve_render_cli PRIVATE spacecurve::render CLI11::CLI11 fmt::fmt)
spacecurve_warnings(spacecurve_render_cli)
add_dependencies(spacecurve_cli spacecurve_render_cli)
install(TARGETS spacecurve_render_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
