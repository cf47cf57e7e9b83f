// Runs one shader unit-test kernel (tests/shaders/unit_*.comp) over a batch of fixed-size
// records, and the bookkeeping every shader unit test prints: worst relative error, worst error in
// units of the function's own conditioning, and disagreement counts against the double reference.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vk/context.h"

namespace curtain::test {

// Records are `inWords` 32-bit words in and `outWords` out; binding 0 in, binding 1 out, push
// constants gpu::UnitTestPush {count, mode}. Returns count * outWords words.
std::vector<uint32_t> runUnitKernel(vk::Context& ctx, const char* kernel,
                                    const std::vector<uint32_t>& input, uint32_t inWords,
                                    uint32_t outWords, uint32_t mode = 0);

// A table a kernel reads besides its records: a storage buffer, or a uniform texel buffer viewed
// in texelFormat when that is set.
struct UnitBuffer {
  uint32_t binding;
  std::vector<uint32_t> words;
  VkFormat texelFormat = VK_FORMAT_UNDEFINED;
};
// The same with extra tables bound at their bindings.
std::vector<uint32_t> runUnitKernel(vk::Context& ctx, const char* kernel,
                                    const std::vector<uint32_t>& input, uint32_t inWords,
                                    uint32_t outWords, uint32_t mode,
                                    const std::vector<UnitBuffer>& extra);

// Packs floats and vectors into a record (in order).
struct RecordWriter {
  std::vector<uint32_t>& words;
  void f(float v) { words.push_back(std::bit_cast<uint32_t>(v)); }
  void u(uint32_t v) { words.push_back(v); }
  void v3(glm::vec3 v) { f(v.x); f(v.y); f(v.z); }
  void pad(size_t recordWords) {
    while (words.size() % recordWords != 0) words.push_back(0u);
  }
};
inline float asFloat(uint32_t w) { return std::bit_cast<float>(w); }

inline constexpr double kFloatEps = 1.0 / 16777216.0;  // 2^-24: unit roundoff of float

// One function's figures. `worstUlps` is the worst error divided by eps times the function's
// condition scale (what a backward-stable float evaluation can achieve at that input); the test
// bound applies to it. `disagreements` counts hit/miss or branch decisions that differ from the
// double reference; `unexplained` those that are not within rounding of the decision boundary.
struct FunctionFigures {
  std::string name;
  size_t inputs = 0;
  double worstRelative = 0.0;  // worst |gpu - ref| / |ref| over the compared outputs
  double worstUlps = 0.0;
  size_t disagreements = 0;
  size_t unexplained = 0;
  double boundUlps = 0.0;
  std::string note;
  void relative(double gpu, double ref) {
    double d = std::abs(gpu - ref);
    double r = d == 0.0 ? 0.0 : d / std::max(std::abs(ref), std::numeric_limits<double>::min());
    if (!(r <= worstRelative)) worstRelative = r;  // NaN wins
  }
  void ulps(double error, double scale) {
    double u = error / (kFloatEps * scale);
    if (!(u <= worstUlps)) worstUlps = u;
  }
};

// Prints the row, appends it to test-output/shaderlib/<name>.md (the folder's report.md is
// rebuilt from those), and checks the bound and that nothing is unexplained.
void reportAndCheck(const FunctionFigures& f);

}  // namespace curtain::test
