// The arithmetic whose error analysis assumes that every product and sum rounds on its own (the
// watertight triangle test's edge functions and the origin offset; the slab tests too) is `precise`
// in the GLSL, so the SPIR-V marks it NoContraction and no driver may fuse it into a multiply-add.
// lavapipe does not fuse, so no image test here can see a missing `precise`; this reads the
// trace kernel's SPIR-V instead. A contraction candidate is an FAdd or FSub with an operand that
// an FMul, VectorTimesScalar or Dot in the same function produced; every candidate in the listed
// functions must carry NoContraction.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "render/embedded_shaders.h"

namespace curtain::test {
namespace {

constexpr uint32_t kOpName = 5, kOpFunction = 54, kOpFunctionEnd = 56, kOpLoad = 61, kOpStore = 62,
                   kOpDecorate = 71, kOpCompositeExtract = 81, kOpFAdd = 129, kOpFSub = 131,
                   kOpFMul = 133, kOpVectorTimesScalar = 142, kOpDot = 148,
                   kDecorationNoContraction = 42;

struct Candidates {
  size_t total = 0;
  size_t marked = 0;
};

// Per function (its name up to the '(' of glslang's mangling): its contraction candidates and how
// many carry NoContraction. A product reaches the sum directly, through a local variable (stored,
// then loaded) or as a component of a vector product.
std::map<std::string, Candidates> contractionCandidates(std::span<const uint32_t> spirv) {
  std::map<uint32_t, std::string> names;
  std::set<uint32_t> noContraction;
  for (size_t i = 5; i < spirv.size();) {
    const uint32_t count = spirv[i] >> 16, op = spirv[i] & 0xFFFFu;
    if (count == 0) break;
    if (op == kOpName) {
      const char* text = reinterpret_cast<const char*>(&spirv[i + 2]);
      std::string name(text);
      names[spirv[i + 1]] = name.substr(0, name.find('('));
    } else if (op == kOpDecorate && spirv[i + 2] == kDecorationNoContraction) {
      noContraction.insert(spirv[i + 1]);
    }
    i += count;
  }
  std::map<std::string, Candidates> out;
  std::string function;
  std::set<uint32_t> products;
  for (size_t i = 5; i < spirv.size();) {
    const uint32_t count = spirv[i] >> 16, op = spirv[i] & 0xFFFFu;
    if (count == 0) break;
    if (op == kOpFunction) {
      function = names[spirv[i + 2]];
      products.clear();
    } else if (op == kOpFunctionEnd) {
      function.clear();
    } else if (!function.empty() && op == kOpStore && count >= 3) {
      if (products.count(spirv[i + 2])) products.insert(spirv[i + 1]);  // the variable holds one
    } else if (!function.empty() && (op == kOpLoad || op == kOpCompositeExtract) && count >= 4) {
      if (products.count(spirv[i + 3])) products.insert(spirv[i + 2]);
    } else if (!function.empty() && count >= 5) {
      const uint32_t result = spirv[i + 2], a = spirv[i + 3], b = spirv[i + 4];
      if (op == kOpFMul || op == kOpVectorTimesScalar || op == kOpDot) products.insert(result);
      if ((op == kOpFAdd || op == kOpFSub) && (products.count(a) || products.count(b))) {
        Candidates& c = out[function];
        ++c.total;
        c.marked += noContraction.count(result);
      }
    }
    i += count;
  }
  return out;
}

TEST(NoContraction, ErrorAnalysedArithmeticIsPreciseInTheTraceKernel) {
  const auto spirv = curtain_shaders_find("trace");
  ASSERT_FALSE(spirv.empty());
  const auto candidates = contractionCandidates(spirv);
  for (const char* f : {"intersectTriangle", "offsetRayOrigin"}) {
    const auto it = candidates.find(f);
    ASSERT_NE(it, candidates.end()) << f << " has no multiply-add candidates in trace.spv";
    std::printf("[precise] %-18s %zu of %zu contraction candidates marked NoContraction\n", f,
                it->second.marked, it->second.total);
    EXPECT_GT(it->second.total, 0u) << f;
    EXPECT_EQ(it->second.marked, it->second.total) << f;
  }
  // The slab tests are `precise` too, but a difference times an inverse direction offers nothing to
  // fuse: no candidate may be left unmarked should one appear.
  for (const char* f : {"wideChildren", "slabInterval"}) {
    const auto it = candidates.find(f);
    const Candidates c = it == candidates.end() ? Candidates{} : it->second;
    std::printf("[precise] %-18s %zu of %zu contraction candidates marked NoContraction\n", f,
                c.marked, c.total);
    EXPECT_EQ(c.marked, c.total) << f;
  }
}

// The reader can fail: a routine nobody marked (the sphere test, whose error the origin offset
// absorbs instead) has candidates without NoContraction.
TEST(NoContraction, UnmarkedArithmeticIsSeen) {
  const auto candidates = contractionCandidates(curtain_shaders_find("trace"));
  const auto it = candidates.find("intersectSphere");
  ASSERT_NE(it, candidates.end());
  std::printf("[precise] intersectSphere    %zu of %zu candidates marked\n", it->second.marked,
              it->second.total);
  EXPECT_LT(it->second.marked, it->second.total);
}

}  // namespace
}  // namespace curtain::test
