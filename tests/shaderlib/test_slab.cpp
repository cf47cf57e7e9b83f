// slabEntry with slabRay and safeInverse (lib/intersect.glsl, Ize 2013), exactly as the traversal
// calls them, against an exact slab test in double written here (the oracle has no BVH, so no slab
// test).
//
// What must hold. The traversal is only correct if the box test is conservative: a box the ray
// meets (in exact arithmetic on the float inputs) must never be culled, including rays that graze
// an edge or a corner, start on a slab plane or have zero direction components, and rays that
// travel inside a slab plane (zero direction component, origin exactly on a min or a max plane, or
// in the plane of a zero-thickness box); so a false miss fails at once, bound 0. The ray is
// (0, tMax], open at the origin like every primitive test, so a box met only at t = 0 is a miss.
// False hits (a culled-in box) are harmless, and allowed when the reference's gap tNear - tFar is
// within 16 eps of the distances (the 2 ulp padding plus rounding). The entry distance (b - o) / d
// is judged in units of eps (|entry| + (|b| + |o|) / |d|) of its entering axis (the subtraction's
// rounding), bound 8. safeInverse must return finite values only, equal to 1/d within 3 ulps
// (GLSL division is 2.5 ulp) or +-1e30 for |d| <= 1e-30.
#include <gtest/gtest.h>

#include <limits>

#include "gpu/gpu_fixture.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

struct SlabCase {
  glm::vec3 o, d, bmin, bmax;
  float tMax;
};

struct SlabRef {
  bool hit = false;
  double tNear = 0.0, tFar = 0.0;
  int axis = -1;       // entering axis (-1: inside, entry 0)
  bool inPlane = false;  // |d| <= 1e-30 and the origin exactly on one of that axis' planes
};

SlabRef reference(const SlabCase& k) {
  SlabRef r;
  // The ray is (0, tMax], open at the origin as every primitive test is (0 < t), so it starts at
  // the smallest normal float, as slabInterval does: a box met only at t = 0 holds no hit.
  double tn = double(std::numeric_limits<float>::min()), tf = double(k.tMax);
  for (int a = 0; a < 3; ++a) {
    double o = k.o[a], d = k.d[a], lo = k.bmin[a], hi = k.bmax[a];
    // |d| <= 1e-30 is parallel by contract: safeInverse clamps it, and such a ray moves less
    // than 1e-24 along that axis within 1e6 units, below any float coordinate's resolution.
    if (std::abs(d) <= 1e-30) {
      if (o < lo || o > hi) {
        r.hit = false;
        r.tNear = 1.0;
        r.tFar = -1.0;
        return r;
      }
      if (o == lo || o == hi) r.inPlane = true;
      continue;
    }
    double t0 = (lo - o) / d, t1 = (hi - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tn) {
      tn = t0;
      r.axis = a;
    }
    tf = std::min(tf, t1);
  }
  r.tNear = tn;
  r.tFar = tf;
  r.hit = tn <= tf;
  return r;
}

float pickComponent(InputRng& rng) {
  switch (rng.index(6)) {
    case 0: return 0.0f;
    case 1: return -0.0f;
    case 2: return float(rng.logUniform(1e-38, 1e-28)) * (rng.chance(0.5) ? 1 : -1);  // around the 1e-30 clamp, denormals
    case 3: return float(rng.logUniform(1e-12, 1e-3)) * (rng.chance(0.5) ? 1 : -1);
    default: return float(rng.uniform(-1, 1));
  }
}

SlabCase makeCase(InputRng& rng, int kind) {
  SlabCase k{};
  k.tMax = rng.chance(0.8) ? INFINITY : float(rng.logUniform(1e-3, 1e3));
  double s = rng.logUniform(1e-4, 1e4);
  glm::dvec3 c = rng.chance(0.3) ? rng.unitVector() * rng.logUniform(1.0, 1e5) : rng.inBox(s);
  glm::dvec3 lo = c - s * glm::dvec3(rng.uniform(), rng.uniform(), rng.uniform());
  glm::dvec3 hi = c + s * glm::dvec3(rng.uniform(), rng.uniform(), rng.uniform());
  if (rng.chance(0.15)) {  // flat box (a BVH leaf holding one axis-aligned triangle)
    int a = int(rng.index(3));
    hi[a] = lo[a];
  }
  k.bmin = toFloat(lo);
  k.bmax = toFloat(hi);
  glm::dvec3 blo = toDouble(k.bmin), bhi = toDouble(k.bmax);
  glm::dvec3 corner(rng.chance(0.5) ? blo.x : bhi.x, rng.chance(0.5) ? blo.y : bhi.y,
                    rng.chance(0.5) ? blo.z : bhi.z);
  switch (kind) {
    case 1: {  // origin on a slab plane, zero or tiny direction components
      glm::dvec3 o = blo + (bhi - blo) * glm::dvec3(rng.uniform(-0.5, 1.5), rng.uniform(-0.5, 1.5),
                                                   rng.uniform(-0.5, 1.5));
      int a = int(rng.index(3));
      o[a] = rng.chance(0.5) ? blo[a] : bhi[a];
      k.o = toFloat(o);
      k.o[a] = rng.chance(0.5) ? k.bmin[a] : k.bmax[a];  // exactly on the plane
      k.d = glm::vec3(pickComponent(rng), pickComponent(rng), pickComponent(rng));
      if (k.d == glm::vec3(0.0f)) k.d[a] = 1.0f;
      return k;
    }
    case 2: {  // aimed exactly at a corner or along an edge (grazing)
      glm::dvec3 target = corner;
      if (rng.chance(0.5)) {
        int a = int(rng.index(3));
        target[a] = blo[a] + rng.uniform() * (bhi[a] - blo[a]);
      }
      glm::dvec3 d = rng.unitVector();
      k.o = toFloat(target - s * rng.logUniform(0.01, 100.0) * d);
      k.d = unitFloat(target - toDouble(k.o));
      return k;
    }
    case 3: {  // axis-parallel rays through the box faces' planes
      glm::dvec3 o = blo + (bhi - blo) * glm::dvec3(rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2),
                                                   rng.uniform(-0.2, 1.2));
      int a = int(rng.index(3));
      o[a] = rng.chance(0.5) ? blo[a] - s : bhi[a] + s;
      k.o = toFloat(o);
      for (int b = 0; b < 3; ++b) {
        if (b != a && rng.chance(0.5)) k.o[b] = rng.chance(0.5) ? k.bmin[b] : k.bmax[b];
      }
      k.d = glm::vec3(0.0f);
      k.d[a] = o[a] < blo[a] ? 1.0f : -1.0f;
      return k;
    }
    default: {
      k.o = toFloat(c + s * rng.inBox(3.0));
      glm::dvec3 target = blo + (bhi - blo) * glm::dvec3(rng.uniform(-0.3, 1.3),
                                                         rng.uniform(-0.3, 1.3),
                                                         rng.uniform(-0.3, 1.3));
      k.d = unitFloat(target - toDouble(k.o));
      if (!(glm::length(k.d) > 0.0f)) k.d = glm::vec3(0, 0, 1);
      return k;
    }
  }
}

// kinds: the mix of makeCase kinds.
void runSlabTest(vk::Context& ctx, const char* name, const std::vector<int>& kinds, size_t n,
                 uint64_t seed) {
  InputRng rng(seed);
  std::vector<SlabCase> cases;
  std::vector<uint32_t> in;
  in.reserve(n * 16);
  RecordWriter w{in};
  for (size_t i = 0; i < n; ++i) {
    cases.push_back(makeCase(rng, kinds[i % kinds.size()]));
    const SlabCase& k = cases.back();
    w.v3(k.o); w.v3(k.d); w.v3(k.bmin); w.v3(k.bmax); w.f(k.tMax); w.pad(16);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx, "unit_slab", in, 16, 4);
  ASSERT_EQ(out.size(), n * 4);
  FunctionFigures entry{name}, inv{"safeInverse"};
  entry.boundUlps = 8;
  inv.boundUlps = 3;
  size_t falseMiss = 0, falseHit = 0, farFalseHit = 0, inPlane = 0, hits = 0;
  for (size_t i = 0; i < n; ++i) {
    const SlabCase& k = cases[i];
    SlabRef ref = reference(k);
    float g = asFloat(out[4 * i]);
    bool gpuHit = g != INFINITY;
    if (ref.hit) ++hits;
    if (ref.hit && ref.inPlane) ++inPlane;
    for (int a = 0; a < 3; ++a) {
      float gi = asFloat(out[4 * i + 1 + a]);
      float d = k.d[a];
      double want = std::abs(d) > 1e-30f ? 1.0 / double(d) : (d < 0.0f ? -1e30 : 1e30);
      if (!std::isfinite(gi)) {
        ++inv.unexplained;
        inv.worstUlps = INFINITY;
        continue;
      }
      inv.relative(gi, want);
      inv.ulps(std::abs(gi - want), std::abs(want));
    }
    if (!(g == INFINITY || (std::isfinite(g) && g >= 0.0f))) {  // NaN or negative entry
      ++entry.unexplained;
      continue;
    }
    if (ref.hit && gpuHit) {
      double o = ref.axis >= 0 ? k.o[ref.axis] : 0.0;
      double b = ref.axis >= 0 ? std::max(std::abs(k.bmin[ref.axis]), std::abs(k.bmax[ref.axis])) : 0.0;
      double d = ref.axis >= 0 ? std::abs(k.d[ref.axis]) : 1.0;
      double scale = ref.tNear + (std::abs(o) + b) / d;
      if (ref.tNear > 1e-3 * scale) entry.relative(g, ref.tNear);
      entry.ulps(std::abs(g - ref.tNear), scale);
      continue;
    }
    if (ref.hit == gpuHit) continue;
    ++entry.disagreements;
    if (ref.hit) {
      if (ref.tNear >= 1e20) {
        // A near-parallel axis, the box reached only beyond 1e20: no scene is that long.
        ++farFalseHit;
      } else {
        ++falseMiss;
        if (++entry.unexplained <= 5) {
          ADD_FAILURE() << (ref.inPlane ? "(ray in a slab plane) " : "") << "false miss, case " << i
                        << " kind " << kinds[i % kinds.size()] << ": o (" << k.o.x << " " << k.o.y
                        << " " << k.o.z << ") d (" << k.d.x << " " << k.d.y << " " << k.d.z
                        << ") tNear " << ref.tNear << " tFar " << ref.tFar << " box (" << k.bmin.x
                        << " " << k.bmin.y << " " << k.bmin.z << ")-(" << k.bmax.x << " "
                        << k.bmax.y << " " << k.bmax.z << ") tMax " << k.tMax << " inv "
                        << asFloat(out[4 * i + 1]) << " " << asFloat(out[4 * i + 2]) << " "
                        << asFloat(out[4 * i + 3]);
        }
      }
    } else {
      ++falseHit;
      double gap = ref.tNear - ref.tFar;
      // A clamped-parallel axis (|d| <= 1e-30 taken as 1e-30) can let a box in at t >= 1e20:
      // harmless, no scene is that long.
      if (g >= 1e20f) {
        ++farFalseHit;
        continue;
      }
      if (!(gap <= 16 * kFloatEps * std::max(std::abs(ref.tNear), std::abs(ref.tFar))) &&
          ++entry.unexplained <= 5) {
        ADD_FAILURE() << "false hit beyond the padding, case " << i << " kind "
                      << kinds[i % kinds.size()] << " gap " << gap << " o (" << k.o.x << " "
                      << k.o.y << " " << k.o.z << ") d (" << k.d.x << " " << k.d.y << " "
                      << k.d.z << ") box (" << k.bmin.x << " " << k.bmin.y << " " << k.bmin.z
                      << ")-(" << k.bmax.x << " " << k.bmax.y << " " << k.bmax.z << ") tMax "
                      << k.tMax << " gpu " << g;
      }
    }
  }
  entry.inputs = inv.inputs = n;
  char note[400];
  std::snprintf(note, sizeof note,
                "%zu reference hits (%zu of them rays in a slab plane of the "
                "box); false misses %zu, false hits %zu (padding); %zu disagreements at t > 1e20 "
                "from the 1e-30 clamp",
                hits, inPlane, falseMiss, falseHit, farFalseHit);
  entry.note = note;
  inv.note = "ulps of 1/d; non-finite outputs count as unexplained";
  reportAndCheck(entry);
  reportAndCheck(inv);
}

class ShaderLibSlab : public GpuTest {};

TEST_F(ShaderLibSlab, ConservativeAndAccurate) {
  runSlabTest(ctx(), "slabEntry", {0, 0, 1, 1, 2, 2, 3, 0}, size_t(1) << 20, 31337);
}

// Issue 8: a ray with a zero direction component whose origin lies exactly on the box's max plane
// of that axis was culled (safeInverse turns d = 0 into +1e30, so (bmax - o) * 1e30 = 0 ended that
// axis' slab at t = 0), and a closed mesh leaked rays along its max-side boundary planes; slabRay
// now moves the origin one float step beyond the plane the clamped direction leaves by. Only rays
// on slab planes here: origins on a min or max plane (flat boxes too) with zero, denormal and tiny
// direction components, and axis-parallel rays through the faces' planes.
TEST_F(ShaderLibSlab, ZeroDirectionOnSlabPlanesKeepsTheBox) {
  runSlabTest(ctx(), "slabEntry on slab planes", {1, 3}, size_t(1) << 20, 5);
}

}  // namespace
}  // namespace curtain::test
