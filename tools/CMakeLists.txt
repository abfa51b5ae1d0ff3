add_executable(spacecurve_cli spacecurve.cpp plan_command.cpp fit_cylinder_command.cpp cylinder_options.cpp convert_command.cpp yaml_config.cpp export_options.cpp
  clearance_options.cpp)
set_target_properties(spacecurve_cli PROPERTIES OUTPUT_NAME spacecurve)
target_link_libraries(spacecurve_cli PRIVATE spacecurve::spacecurve CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)
spacecurve_warnings(spacecurve_cli)
install(TARGETS spacecurve_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
