# cs::render_glsl: our GLSL (glsl/shaders, embedded into the binary), the shading parameters
# packed for it, and ParaView's shader replacements made from it. No GL calls, so it is
# built always, and position independent for the ParaView plugin (src/paraview).
set(shader_dir ${CMAKE_CURRENT_SOURCE_DIR}/glsl/shaders)
file(GLOB shader_files CONFIGURE_DEPENDS ${shader_dir}/*.glsl ${shader_dir}/*.vert ${shader_dir}/*.frag)
# The parameter blocks' one description (glsl/gpu_layout.txt) becomes their GLSL structs and
# enums (gpu_layout.glsl, embedded with the others) and their C++ twins (gpu_layout.h).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(layout_glsl ${CMAKE_CURRENT_BINARY_DIR}/gpu_layout.glsl)
set(layout_header ${CMAKE_CURRENT_BINARY_DIR}/gpu_layout.h)
add_custom_command(
  OUTPUT ${layout_glsl} ${layout_header}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/glsl/gen_gpu_layout.py
          ${CMAKE_CURRENT_SOURCE_DIR}/glsl/gpu_layout.txt ${layout_glsl} ${layout_header}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/gen_gpu_layout.py ${CMAKE_CURRENT_SOURCE_DIR}/glsl/gpu_layout.txt
  COMMENT "Generating the GPU parameter layout"
  VERBATIM)
include(EmbedShaders)
cs_embed_shaders(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp FILES ${shader_files} ${layout_glsl})
add_library(cs_render_glsl
  glsl/gpu_shading_params.cpp
  glsl/paraview_shaders.cpp
  glsl/shader_variant.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
  ${layout_header})
add_library(cs::render_glsl ALIAS cs_render_glsl)
target_include_directories(cs_render_glsl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cs_render_glsl PUBLIC cs::core)
set_target_properties(cs_render_glsl PROPERTIES POSITION_INDEPENDENT_CODE ON)
cs_set_warnings(cs_render_glsl)

# cs::render: the renderer interface and its backends: cpu/ (Embree + TBB) and gl/
# (OpenGL 4.5 through libepoxy; EGL headless). Only gl/ includes GL or EGL headers.
add_library(cs_render
  aov.cpp
  analysis_map.cpp
  frame.cpp
  line_overlay.cpp
  transparent_background.cpp
  mapping_plot.cpp
  render_settings.cpp
  renderer_registry.cpp
  sample_offsets.cpp
  cpu/cpu_renderer.cpp
  cpu/curve_pass.cpp
  cpu/volume_pass.cpp
  cpu/embree_meshes.cpp
  cpu/pattern_levels.cpp
  cpu/surface_analysis.cpp)
add_library(cs::render ALIAS cs_render)
target_include_directories(cs_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_render PUBLIC cs::core cs::geom cs::render_glsl PRIVATE embree TBB::tbb)
cs_set_warnings(cs_render)

option(CS_WITH_GL "Build the OpenGL 4.5 backend (libepoxy, EGL)" ON)
if(CS_WITH_GL)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
  if(NOT EPOXY_FOUND)
    cs_optional_missing("libepoxy not found: the OpenGL backend is off (apt-get install libepoxy-dev)")
    set(CS_WITH_GL OFF)
  endif()
endif()
if(CS_WITH_GL)
  target_sources(cs_render PRIVATE
    gl/egl_context.cpp
    gl/gl_program.cpp
    gl/gpu_params.cpp
    gl/scene_buffers.cpp
    gl/program_cache.cpp
    gl/floor_frames.cpp
    gl/frame_targets.cpp
    gl/frame_texture.cpp
    gl/gl_renderer.cpp)
  target_link_libraries(cs_render PRIVATE PkgConfig::EPOXY)
  target_compile_definitions(cs_render PRIVATE CS_HAVE_GL=1)
  # The windowed context (for the viewer) needs GLFW; headless rendering does not.
  pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
  if(GLFW3_FOUND)
    target_sources(cs_render PRIVATE gl/glfw_context.cpp)
    target_link_libraries(cs_render PUBLIC PkgConfig::GLFW3)
    set(CS_WITH_GLFW ON PARENT_SCOPE)
  else()
    cs_optional_missing("GLFW not found: no windowed OpenGL context (apt-get install libglfw3-dev)")
  endif()
endif()
set(CS_WITH_GL ${CS_WITH_GL} PARENT_SCOPE)
