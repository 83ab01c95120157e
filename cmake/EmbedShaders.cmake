# cs_embed_shaders(OUTPUT out.cpp FILES a.glsl b.frag ...): generates a source file with
# cs::render::gl::shader_source(name), so the program carries its shaders and needs no
# files at run time. Rebuilt whenever a shader changes.
function(cs_embed_shaders)
  cmake_parse_arguments(E "" "OUTPUT" "FILES" ${ARGN})
  # A list in a COMMAND would split into arguments: pass it joined by '|'.
  string(REPLACE ";" "|" files "${E_FILES}")
  add_custom_command(
    OUTPUT ${E_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${E_OUTPUT} "-DFILES=${files}"
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    DEPENDS ${E_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
endfunction()
