cmake_minimum_required(VERSION 3.25)
project(curtain VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# Third-party scenes live beside the repository (design.md §2), never inside it.
set(CURTAIN_SCENES_DIR "${CMAKE_SOURCE_DIR}/../shared/scenes" CACHE PATH
    "Folder with the shared third-party scenes (spd/, gltf/, cornell-box/, meshes/)")
option(CURTAIN_REQUIRE_SCENES "Fail (not skip) tests whose shared scenes are missing (CI)" OFF)
if(CURTAIN_REQUIRE_SCENES AND NOT IS_DIRECTORY "${CURTAIN_SCENES_DIR}/spd")
  message(FATAL_ERROR "CURTAIN_REQUIRE_SCENES is ON but ${CURTAIN_SCENES_DIR} holds no shared "
                      "scenes (spd/, gltf/, cornell-box/, meshes/): set CURTAIN_SCENES_DIR")
endif()

find_package(Vulkan REQUIRED)
# Host-side specialisation of the kernels (host/vk/spirv_specialise.h); Debian's spirv-tools.
find_package(SPIRV-Tools-opt REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyexr REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(GTest REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

# -Wall -Wextra, kept at zero. The one exception: Vulkan's `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}`
# idiom value-initialises the other members by the language rules; -Wextra would flag each use.
set(CURTAIN_WARNINGS -Wall -Wextra -Wno-missing-field-initializers)

include(cmake/Shaders.cmake)

add_subdirectory(host)
add_subdirectory(shaders)

enable_testing()
add_subdirectory(tests)
add_subdirectory(tools)
