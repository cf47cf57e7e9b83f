# libFuzzer targets (issue 18), a project of their own so that the fuzz build never touches the
# plain one:
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCURTAIN_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz -j2
# (tools/fuzz.sh does this, runs every target and replays tests/fuzz/regressions). host/core is
# compiled again here with -fsanitize=fuzzer-no-link,address,undefined, and with it the
# implementations of stb_image, tinyexr, tinygltf and tinyobjloader (third_party.cpp), so that
# coverage and the sanitizers reach the libraries that parse the bytes.
cmake_minimum_required(VERSION 3.25)
project(curtain_fuzz LANGUAGES C CXX)

option(CURTAIN_FUZZ "Build the libFuzzer targets (clang++ only)" OFF)
if(NOT CURTAIN_FUZZ)
  message(FATAL_ERROR "tests/fuzz is built only with -DCURTAIN_FUZZ=ON (see tools/fuzz.sh)")
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang++ (-DCMAKE_CXX_COMPILER=clang++), not "
                      "${CMAKE_CXX_COMPILER_ID}")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

get_filename_component(CURTAIN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)  # tinyexr's ZIP and ZIPS decompression (TINYEXR_USE_MINIZ is 0)

# Every UBSan report is fatal too (-fno-sanitize-recover), as ASan's are.
# -O1 and line tables only (whatever CMAKE_BUILD_TYPE says): quick to build, stacks name lines.
set(CURTAIN_FUZZ_FLAGS -O1 -gline-tables-only -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)

file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CURTAIN_ROOT}/host/core/*.cpp)
add_library(curtain_core_fuzz STATIC ${CORE_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/third_party.cpp)
target_include_directories(curtain_core_fuzz PUBLIC ${CURTAIN_ROOT}/host ${CURTAIN_ROOT}/tests
                           /usr/include/stb)
target_link_libraries(curtain_core_fuzz PUBLIC glm::glm nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(curtain_core_fuzz PUBLIC ${CURTAIN_FUZZ_FLAGS})
target_link_options(curtain_core_fuzz PUBLIC -fsanitize=address,undefined)

foreach(target gltf json nff obj heightfield image)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE curtain_core_fuzz)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_${target} PRIVATE -Wall -Wextra)
endforeach()
