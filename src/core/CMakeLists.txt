# cs::core: the shading model as plain C++. No OpenGL, no file formats.
add_library(cs_core
  profile.cpp
  mapping_function.cpp
  mapping_table.cpp
  reflection.cpp
  reflection_lines.cpp
  hatching.cpp
  illumination.cpp
  shading_params.cpp
  colour_map.cpp
  curvature.cpp
  analysis.cpp
  presets.cpp
  shading_model.cpp)
add_library(cs::core ALIAS cs_core)
target_include_directories(cs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_core PUBLIC glm::glm)
# Position independent: the ParaView plugin (a shared module) links it.
set_target_properties(cs_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Poison the desktop GL headers: with these defined, <epoxy/gl.h> stops with #error and
# <GL/gl.h> declares nothing, so a stray GL include in core fails to compile.
target_compile_definitions(cs_core PRIVATE __gl_h_ __glext_h_ __gl_glext_h_)
cs_set_warnings(cs_core)
