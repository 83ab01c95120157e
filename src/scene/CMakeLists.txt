# cs::scene: files and options to a geom::Scene and render settings. The one place that
# knows every reader (the format registry), assembles scenes (models, CAD parts, volumes,
# field lines) and frames them; the programs and the Python module only fill a
# SceneRequest. It reports through a Reporter and never prints.
add_library(cs_scene
  values.cpp
  reporter.cpp
  formats.cpp
  shading_request.cpp
  analysis_request.cpp
  cad_request.cpp
  flow_request.cpp
  curve_request.cpp
  volume_request.cpp
  load_scene.cpp
  option_table.cpp
  benchmark.cpp)
add_library(cs::scene ALIAS cs_scene)
target_include_directories(cs_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_scene PUBLIC cs::core cs::geom cs::flow cs::io cs::render)
if(TARGET cs::cad)
  target_link_libraries(cs_scene PUBLIC cs::cad)
endif()
if(TARGET cs::ugrid)
  target_link_libraries(cs_scene PUBLIC cs::ugrid)
endif()
cs_set_warnings(cs_scene)
