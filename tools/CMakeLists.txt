if(NOT TARGET curtain_render)
  return()
endif()
# Benchmarks and tools: every tools/bench_*.cpp is a program of its own linking the core library
# (and the renderer and oracle, for those that trace).
file(GLOB CURTAIN_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS CURTAIN_BENCHES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE curtain_render curtain_oracle)
  target_compile_options(${name} PRIVATE ${CURTAIN_WARNINGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
endforeach()
