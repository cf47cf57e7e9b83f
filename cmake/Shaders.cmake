# Compiles GLSL compute shaders to SPIR-V at build time (glslangValidator with a depfile, so an
# edited include rebuilds what uses it), validates each with spirv-val, and embeds all of them into
# one generated C++ source so that the binary needs no files beside it.
function(curtain_add_shaders target)
  set(spv_files)
  set(names)
  foreach(src IN LISTS ARGN)
    get_filename_component(name "${src}" NAME_WE)
    set(spv "${CMAKE_CURRENT_BINARY_DIR}/spv/${name}.spv")
    set(dep "${CMAKE_CURRENT_BINARY_DIR}/spv/${name}.d")
    add_custom_command(
      OUTPUT "${spv}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/spv"
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 -I${CMAKE_SOURCE_DIR}/shaders
              --quiet --depfile "${dep}" -o "${spv}" "${src}"
      COMMAND ${SPIRV_VAL} --target-env vulkan1.2 --scalar-block-layout "${spv}"
      DEPENDS "${src}"
      DEPFILE "${dep}"
      COMMENT "GLSL ${name}.comp -> SPIR-V (validated)"
      VERBATIM)
    list(APPEND spv_files "${spv}")
    list(APPEND names "${name}")
  endforeach()
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded.cpp")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} "-DNAMES=${names}" "-DFILES=${spv_files}"
            -DSYMBOL=${target} -P ${CMAKE_SOURCE_DIR}/cmake/EmbedSpirv.cmake
    DEPENDS ${spv_files} ${CMAKE_SOURCE_DIR}/cmake/EmbedSpirv.cmake
    COMMENT "Embedding SPIR-V for ${target}"
    VERBATIM)
  add_library(${target} STATIC "${out}")
  target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR}/host)
endfunction()
