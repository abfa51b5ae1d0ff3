add_executable(spacecurve_cli spacecurve.cpp plan_command.cpp fit_cylinder_command.cpp cylinder_options.cpp error_line.cpp)
set_target_properties(spacecurve_cli PROPERTIES OUTPUT_NAME spacecurve)
target_link_libraries(spacecurve_cli PRIVATE spacecurve::spacecurve CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
spacecurve_warnings(spacecurve_cli)
