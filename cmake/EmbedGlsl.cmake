# duo_embed_glsl(TARGET NAME FILE...) turns GLSL files into a generated header
# <NAME>.h holding one std::string_view per file (its stem, '-' -> '_'), so
# shaders live in their own .glsl files and are rebuilt when they change.
set(DUO_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_glsl_run.cmake)

function(duo_embed_glsl target name)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(out ${out_dir}/${name}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} "-DFILES=${ARGN}" -P ${DUO_EMBED_SCRIPT}
    DEPENDS ${ARGN} ${DUO_EMBED_SCRIPT}
    COMMENT "Embedding GLSL into ${name}.h"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
  target_include_directories(${target} PRIVATE ${out_dir})
endfunction()
