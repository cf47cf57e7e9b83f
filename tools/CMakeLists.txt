# Benchmarks and tools: every tools/bench_*.cpp is a program of its own linking the core library
# (and the renderer and oracle, for those that trace).
file(GLOB CURTAIN_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS CURTAIN_BENCHES)
  get_filename_component(name "${src}" NAME_WE)
  # bench_trace compares with Embree and is left out where Embree is not installed.
  if(name STREQUAL "bench_trace" AND NOT TARGET curtain_embree)
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE curtain_render curtain_oracle)
  if(name STREQUAL "bench_trace")
    target_link_libraries(${name} PRIVATE curtain_embree)
    target_compile_definitions(${name} PRIVATE CURTAIN_SCENES_DIR="${CURTAIN_SCENES_DIR}")
  endif()
  target_compile_options(${name} PRIVATE ${CURTAIN_WARNINGS})
  target_compile_definitions(${name} PRIVATE CURTAIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
endforeach()
