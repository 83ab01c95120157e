add_executable(cycleshade
  main.cpp
  cli_values.cpp
  shading_options.cpp
  render_command.cpp
  plot_command.cpp
  bench_command.cpp
  cad_options.cpp
  streamlines_command.cpp
  flow_options.cpp
  curve_options.cpp
  progress.cpp
  volume_options.cpp)
target_link_libraries(cycleshade PRIVATE cs::core cs::geom cs::flow cs::io cs::render CLI11::CLI11
  nlohmann_json::nlohmann_json)
if(TARGET cs::cad)
  target_link_libraries(cycleshade PRIVATE cs::cad)
endif()
if(TARGET cs::ugrid)
  target_link_libraries(cycleshade PRIVATE cs::ugrid)
endif()
cs_set_warnings(cycleshade)
