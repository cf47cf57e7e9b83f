// SPIR-V compiled and validated at build time (cmake/Shaders.cmake), embedded in the binary.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace curtain {
// Kernels of shaders/*.comp, by file name without extension ("trace", "resolve").
std::span<const uint32_t> curtain_shaders_find(std::string_view name);
// Test kernels of tests/shaders/*.comp (only linked into test executables).
std::span<const uint32_t> curtain_test_shaders_find(std::string_view name);
}  // namespace curtain
