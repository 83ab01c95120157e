# cs::render: the renderer interface and its backends (cpu/ here; gl/ in its own folder).
add_library(cs_render
  aov.cpp
  frame.cpp
  mapping_plot.cpp
  render_settings.cpp
  renderer_registry.cpp
  cpu/cpu_renderer.cpp
  cpu/embree_meshes.cpp)
add_library(cs::render ALIAS cs_render)
target_include_directories(cs_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_render PUBLIC cs::core cs::geom PRIVATE embree TBB::tbb)
cs_set_warnings(cs_render)
