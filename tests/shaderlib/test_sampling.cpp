// lib/sampling.glsl (pcgHash, hashToUnitFloat, pixelSamplePosition, shuffledTableIndex) against
// its host twin host/core/sample_tables.cpp, bit for bit: the oracle places its samples with the
// host version, so any difference would make the GPU and the oracle render different sample
// positions. Bound: zero differing bits. Inputs: random words, 0, ~0, powers of two and their
// neighbours; table entries 0, the largest float below 1 and random; pixel coordinates up to
// 2^32 - 1; indices below 2^sizeLog2 for every sizeLog2 in [1, 32] (the tables use 10 and 12).
#include <gtest/gtest.h>

#include "core/sample_tables.h"
#include "gpu/gpu_fixture.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

class ShaderLibSampling : public GpuTest {};

TEST_F(ShaderLibSampling, BitExactWithHost) {
  const size_t n = size_t(1) << 20;
  InputRng rng(8);
  struct C {
    uint32_t v;
    glm::vec2 entry;
    uint32_t x, y, seed, index, sizeLog2;
  };
  auto word = [&](size_t i) -> uint32_t {
    switch (i % 6) {
      case 0: return 1u << (i / 6 % 32);
      case 1: return (1u << (i / 6 % 32)) - 1u;
      case 2: return ~0u - uint32_t(i / 6 % 4);
      default: return rng.bits();
    }
  };
  std::vector<C> cases;
  std::vector<uint32_t> in;
  RecordWriter w{in};
  const float below1 = std::nextafter(1.0f, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    C c;
    c.v = word(i);
    c.entry = glm::vec2(i % 5 == 0 ? 0.0f : (i % 5 == 1 ? below1 : float(rng.uniform())),
                        i % 7 == 0 ? below1 : float(rng.uniform()));
    c.x = i % 3 == 0 ? rng.bits() : rng.index(16384);
    c.y = i % 3 == 0 ? word(i + 1) : rng.index(16384);
    c.seed = i % 4 == 0 ? word(i + 2) : rng.index(1024);
    c.sizeLog2 = i % 2 == 0 ? (i % 4 == 0 ? 12u : 10u) : 1u + uint32_t(i / 2 % 32);
    c.index = (i % 3 == 1 ? word(i + 3) : rng.bits()) & uint32_t((uint64_t(1) << c.sizeLog2) - 1u);
    cases.push_back(c);
    w.u(c.v); w.f(c.entry.x); w.f(c.entry.y); w.u(c.x); w.u(c.y); w.u(c.seed);
    w.u(c.index); w.u(c.sizeLog2);
    w.pad(8);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_sampling", in, 8, 5);
  ASSERT_EQ(out.size(), n * 5);
  FunctionFigures hash{"pcgHash"}, unit{"hashToUnitFloat"}, pos{"pixelSamplePosition"},
      shuffle{"shuffledTableIndex"};
  for (size_t i = 0; i < n; ++i) {
    const C& c = cases[i];
    if (out[5 * i] != pcgHash(c.v)) ++hash.unexplained;
    float u = hashToUnitFloat(c.v);
    if (out[5 * i + 1] != std::bit_cast<uint32_t>(u)) ++unit.unexplained;
    unit.relative(asFloat(out[5 * i + 1]), u);
    glm::vec2 p = pixelSamplePosition({c.entry}, c.x, c.y, 0, c.seed);
    if (out[5 * i + 2] != std::bit_cast<uint32_t>(p.x) ||
        out[5 * i + 3] != std::bit_cast<uint32_t>(p.y)) {
      ++pos.unexplained;
    }
    if (!(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f)) ++pos.unexplained;
    pos.relative(asFloat(out[5 * i + 2]), p.x);
    if (out[5 * i + 4] != shuffledTableIndex(c.index, c.sizeLog2, c.seed)) ++shuffle.unexplained;
  }
  for (FunctionFigures* f : {&hash, &unit, &pos, &shuffle}) {
    f->inputs = n;
    f->disagreements = f->unexplained;
    f->note = "bit-exact against host/core/sample_tables.cpp";
    reportAndCheck(*f);
  }
}

}  // namespace
}  // namespace curtain::test
