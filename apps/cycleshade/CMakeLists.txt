# The command line's side of cs::scene, shared by cycleshade and cycleshade-view: the
# option table registered with CLI11, and a Reporter that writes to the terminal.
add_library(cs_cli STATIC
  cli_options.cpp
  terminal_reporter.cpp
  usage_error.cpp)
add_library(cs::cli ALIAS cs_cli)
target_include_directories(cs_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_cli PUBLIC cs::scene CLI11::CLI11)
cs_set_warnings(cs_cli)

add_executable(cycleshade
  main.cpp
  render_command.cpp
  plot_command.cpp
  bench_command.cpp
  streamlines_command.cpp
  study_analyze_command.cpp
  continuity_command.cpp
  paraview_preset_command.cpp)
target_link_libraries(cycleshade PRIVATE cs::cli cs::study cs::report nlohmann_json::nlohmann_json)
cs_set_warnings(cycleshade)

# ParaView presets of every built-in preset, generated from our GLSL by the program itself
# (build/paraview/NAME.json; docs/paraview.md). Never copied by hand.
set(paraview_presets default phong fig8a fig8b fig8c fig8d assessment kinks visualization hatched zebra inspect)
set(paraview_files)
foreach(preset ${paraview_presets})
  set(file ${CMAKE_BINARY_DIR}/paraview/cycleshade-${preset}.json)
  add_custom_command(OUTPUT ${file}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/paraview
    COMMAND cycleshade paraview-preset --preset ${preset} -o ${file}
    DEPENDS cycleshade
    COMMENT "ParaView preset ${preset}"
    VERBATIM)
  list(APPEND paraview_files ${file})
endforeach()
add_custom_target(paraview_presets ALL DEPENDS ${paraview_files})
cs_light_optimisation(cs_cli -O1)
cs_light_optimisation(cycleshade -O1)
