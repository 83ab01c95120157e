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
  annotations.cpp
  option_table.cpp
  benchmark.cpp)
add_library(cs::scene ALIAS cs_scene)
target_include_directories(cs_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_scene PUBLIC cs::core cs::geom cs::flow cs::io cs::render)
# The annotations (annotations.cpp) draw with cs::report; its headers stay inside.
target_link_libraries(cs_scene PRIVATE cs::report)
if(TARGET cs::cad)
  target_link_libraries(cs_scene PUBLIC cs::cad)
endif()
if(TARGET cs::ugrid)
  target_link_libraries(cs_scene PUBLIC cs::ugrid)
endif()
# What `cycleshade bench` records carry about their build (benchmark.cpp): the commit, from
# cs/scene/build_info.h, which build_info.cmake writes at every build ("unknown" outside a
# git checkout; rewritten only when it changes); the build type; Embree's version as CMake
# found it (only render/cpu may include Embree); TBB for its version and thread count.
set(cs_scene_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(cs_scene_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${cs_scene_generated}/cs/scene/build_info.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${cs_scene_generated}/cs/scene/build_info.h
  VERBATIM)
add_dependencies(cs_scene cs_scene_build_info)
target_include_directories(cs_scene PRIVATE ${cs_scene_generated})
target_compile_definitions(cs_scene PRIVATE CS_BUILD_TYPE="$<CONFIG>" CS_EMBREE_VERSION="${embree_VERSION}")
target_link_libraries(cs_scene PRIVATE TBB::tbb)
cs_set_warnings(cs_scene)
