# host/core: no Vulkan. Scene model, importers, BVH, sample tables, image I/O.
# Subfolders: core/import (scene importers), core/sampling (sample tables).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(curtain_core STATIC ${CORE_SOURCES})
target_include_directories(curtain_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} /usr/include/stb)
target_link_libraries(curtain_core PUBLIC glm::glm TinyGLTF::TinyGLTF tinyexr::tinyexr
                      nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader stb)
target_compile_options(curtain_core PRIVATE ${CURTAIN_WARNINGS})

# host/oracle: the independent double-precision CPU renderer.
file(GLOB ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/*.cpp)
add_library(curtain_oracle STATIC ${ORACLE_SOURCES})
target_link_libraries(curtain_oracle PUBLIC curtain_core)
target_compile_options(curtain_oracle PRIVATE ${CURTAIN_WARNINGS})

# host/embree: Embree 3 over the same geometry, the second intersection oracle and the benchmark's
# reference; linked only by tools/bench_trace and tests/embree (Debian: libembree-dev).
find_package(embree 3 QUIET)
file(GLOB EMBREE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embree/*.cpp)
if(embree_FOUND)
  add_library(curtain_embree STATIC ${EMBREE_SOURCES})
  target_link_libraries(curtain_embree PUBLIC curtain_oracle embree)
  target_compile_options(curtain_embree PRIVATE ${CURTAIN_WARNINGS})
endif()

# host/vk: the thin Vulkan layer.
file(GLOB VK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vk/*.cpp)
add_library(curtain_vk STATIC ${VK_SOURCES})
target_link_libraries(curtain_vk PUBLIC curtain_core Vulkan::Vulkan PRIVATE SPIRV-Tools-opt)
target_compile_options(curtain_vk PRIVATE ${CURTAIN_WARNINGS})

# host/render: GPU scene upload and the renderer, headless: no window system, no GLFW. The
# preview window's files (render/window_*) are the library curtain_window below.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
list(FILTER RENDER_SOURCES EXCLUDE REGEX "/render/window_[^/]*\\.cpp$")
add_library(curtain_render STATIC ${RENDER_SOURCES})
target_link_libraries(curtain_render PUBLIC curtain_vk curtain_shaders)
target_compile_options(curtain_render PRIVATE ${CURTAIN_WARNINGS})

# The preview window (`curtain view`): GLFW, the swapchain presenter, input and scripted input.
# Only `curtain` and tests/window link it.
file(GLOB WINDOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/window_*.cpp)
find_package(glfw3 REQUIRED)
add_library(curtain_window STATIC ${WINDOW_SOURCES})
target_link_libraries(curtain_window PUBLIC curtain_render PRIVATE glfw)
target_compile_options(curtain_window PRIVATE ${CURTAIN_WARNINGS})

# host/report: the files commands write from measurements (CSV, SVG, Markdown) and the external
# programs they run for them (FLIP's Python, rsvg-convert); nothing in render/ writes reports.
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
add_library(curtain_report STATIC ${REPORT_SOURCES})
target_link_libraries(curtain_report PUBLIC curtain_render)
target_compile_options(curtain_report PRIVATE ${CURTAIN_WARNINGS})

# host/app: the `curtain` command line.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(curtain ${APP_SOURCES})
target_link_libraries(curtain PRIVATE curtain_window curtain_report curtain_oracle)
target_compile_options(curtain PRIVATE ${CURTAIN_WARNINGS})
set_target_properties(curtain PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The version and commit `curtain version` prints and partial renders record (docs/scale_out.md):
# the commit checked out when CMake last configured the build.
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE CURTAIN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
target_compile_definitions(curtain PRIVATE CURTAIN_VERSION="${PROJECT_VERSION}"
                                           CURTAIN_GIT_COMMIT="${CURTAIN_GIT_COMMIT}")
