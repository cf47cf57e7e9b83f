// The GPU's height-field walk (shaders/lib/heightfield.glsl, through the renderer's traversal and
// shaders/trace_rays.comp) against the oracle's brute-force double-precision patches
// (host/oracle/heightfield.h), and against closed forms where they exist.
//
// Tolerance. As tests/gpu/test_hit_agreement.cpp: a ray agrees when both miss, or both hit with
// |t_gpu - t_oracle| <= max(1e-4 t_oracle, 2e-5) (kAbsoluteT below). Float heights and cell coordinates carry ~1e-7 relative
// error, which moves a hit by (error / sin(angle to the surface)): for the grazing set (angles down
// to ~1e-3 rad) a ray that passes within ~1e-4 of a ridge can flip between hit and miss, or between
// two ridges. So the bound is 1 in 10^4 of all rays overall, and 1 in 10^3 within the grazing set,
// every count printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <random>
#include <thread>

#include "core/image_io.h"
#include "core/sample_tables.h"
#include "gpu/gpu_fixture.h"
#include "hf_support.h"
#include "oracle/oracle.h"
#include "oracle/render_image.h"
#include "render/camera_params.h"
#include "render/ray_batch_tracer.h"
#include "render/renderer.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

struct RaySet {
  std::string name;
  std::vector<gpu::TestRay> rays;
};

glm::vec3 unitVector(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  float z = 2.0f * u(rng) - 1.0f, phi = 6.2831853f * u(rng);
  float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return glm::vec3(r * std::cos(phi), z, r * std::sin(phi));
}

// Height of the field's bilinear surface at world (x, z), in double (for placing rays only).
double surfaceY(const oracle::WorldHeightfield& f, double x, double z) {
  double gx = std::clamp((x - f.origin.x) / f.cellSize.x, 0.0, double(f.width - 1) - 1e-9);
  double gz = std::clamp((z - f.origin.z) / f.cellSize.y, 0.0, double(f.height - 1) - 1e-9);
  uint32_t i = uint32_t(gx), j = uint32_t(gz);
  double u = gx - i, v = gz - j;
  return f.at(i, j) * (1 - u) * (1 - v) + f.at(i + 1, j) * u * (1 - v) + f.at(i, j + 1) * (1 - u) * v +
         f.at(i + 1, j + 1) * u * v;
}

std::vector<RaySet> makeRaySets(const Scene& scene, uint32_t seed) {
  const oracle::WorldHeightfield f = oracle::makeWorldHeightfield(scene.heightfields[0]);
  const double x0 = f.origin.x, z0 = f.origin.z;
  const double sx = f.cellSize.x * (f.width - 1), sz = f.cellSize.y * (f.height - 1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<RaySet> sets;
  RaySet camera{"camera", {}};
  gpu::CameraParams cam = makeCameraParams(scene.camera, 160, 120);
  for (uint32_t y = 0; y < 120; ++y) {
    for (uint32_t x = 0; x < 160; ++x) {
      float ndcX = 2.0f * (x + u01(rng)) / 160 - 1.0f, ndcY = 1.0f - 2.0f * (y + u01(rng)) / 120;
      glm::vec3 d = glm::normalize(cam.forward + ndcX * cam.tanHalfFovY * cam.aspect * cam.right +
                                   ndcY * cam.tanHalfFovY * cam.up);
      camera.rays.push_back({cam.position, 0.0f, d, INFINITY});
    }
  }
  sets.push_back(std::move(camera));
  RaySet random{"random (in and around the box)", {}};
  const double span = f.yMax - f.yMin;
  for (int i = 0; i < 35000; ++i) {
    glm::vec3 o(float(x0 - 0.2 * sx + 1.4 * sx * u01(rng)), float(f.yMin - 0.5 * span + 2.0 * span * u01(rng)),
                float(z0 - 0.2 * sz + 1.4 * sz * u01(rng)));
    random.rays.push_back({o, 0.0f, unitVector(rng), INFINITY});
  }
  sets.push_back(std::move(random));
  // Nearly horizontal rays (slopes within +-0.02) started just above or below the surface and
  // 10 cells back: they skim the terrain along long paths.
  RaySet grazing{"grazing (|dy| <= 0.02)", {}};
  for (int i = 0; i < 30000; ++i) {
    double px = x0 + sx * (0.05 + 0.9 * u01(rng)), pz = z0 + sz * (0.05 + 0.9 * u01(rng));
    double offset = (u01(rng) < 0.5 ? -1.0 : 1.0) * span * 1e-3 * (0.1 + u01(rng));
    float phi = 6.2831853f * u01(rng), s = 0.04f * (u01(rng) - 0.5f);
    glm::vec3 d = glm::normalize(glm::vec3(std::cos(phi), s, std::sin(phi)));
    glm::dvec3 p(px, surfaceY(f, px, pz) + offset, pz);
    glm::vec3 o = glm::vec3(p - 10.0 * f.cellSize.x * glm::dvec3(d));
    grazing.rays.push_back({o, 0.0f, d, INFINITY});
  }
  sets.push_back(std::move(grazing));
  RaySet below{"from below", {}};
  for (int i = 0; i < 15000; ++i) {
    glm::vec3 o(float(x0 + sx * u01(rng)), float(f.yMin - 0.3 * span * u01(rng) - 1e-3), float(z0 + sz * u01(rng)));
    glm::vec3 d = unitVector(rng);
    d.y = std::abs(d.y);
    below.rays.push_back({o, 0.0f, glm::normalize(d), INFINITY});
  }
  sets.push_back(std::move(below));
  RaySet outside{"from outside the extent", {}};
  for (int i = 0; i < 15000; ++i) {
    float a = 6.2831853f * u01(rng);
    glm::vec3 o(float(x0 + 0.5 * sx + 0.8 * sx * std::cos(a)), float(f.yMin + 1.3 * span * u01(rng)),
                float(z0 + 0.5 * sz + 0.8 * sz * std::sin(a)));
    glm::vec3 target(float(x0 + sx * u01(rng)), float(f.yMin + span * u01(rng)), float(z0 + sz * u01(rng)));
    outside.rays.push_back({o, 0.0f, glm::normalize(target - o), INFINITY});
  }
  sets.push_back(std::move(outside));
  // Rays lying exactly in one of the extent's four side planes (x or z at its min or max, that
  // direction component exactly 0), from above or below the surface: they meet only the edge
  // curve of the border cells. The field's box is entered through such a plane, which a slab test
  // that turns d = 0 into 1 / 1e30 culled on the max side (tests/shaderlib ShaderLibSlab).
  RaySet inPlane{"in the extent's side planes", {}};
  for (int i = 0; i < 12000; ++i) {
    const int side = i % 4;  // min x, max x, min z, max z
    const bool alongX = side >= 2;  // the ray runs along x in a z plane
    const double fixed = side == 0 ? x0 : side == 1 ? x0 + sx : side == 2 ? z0 : z0 + sz;
    const double along = alongX ? x0 + sx * (-0.2 + 1.4 * u01(rng)) : z0 + sz * (-0.2 + 1.4 * u01(rng));
    glm::vec3 o(float(alongX ? along : fixed), float(f.yMin - 0.3 * span + 1.6 * span * u01(rng)),
                float(alongX ? fixed : along));
    const float a = 6.2831853f * u01(rng);
    glm::vec3 d = alongX ? glm::vec3(std::cos(a), std::sin(a), 0.0f) : glm::vec3(0.0f, std::sin(a), std::cos(a));
    inPlane.rays.push_back({o, 0.0f, d, INFINITY});
  }
  sets.push_back(std::move(inPlane));
  return sets;
}

template <typename F>
void parallelFor(size_t n, F f) {
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < 2; ++t) {
    threads.emplace_back([&, t]() {
      for (size_t i = t; i < n; i += 2) f(i);
    });
  }
  for (auto& th : threads) th.join();
}

// Hits a few thousandths from the ray's origin (random and grazing origins close to the surface)
// carry the absolute error of the float origin and heights (coordinates up to 8: ulp 5e-7, times the
// few operations of the grid transform), not a relative one.
constexpr double kAbsoluteT = 2e-5;

struct Agreement {
  size_t rays = 0, hits = 0, agree = 0, mismatches = 0;
  double maxRelT = 0.0;     // over hits at t >= 0.1
  double maxAbsNear = 0.0;  // |t error| over hits at t < 0.1
};

Agreement compare(const std::vector<gpu::TestHit>& gpuHits, const std::vector<oracle::Hit>& ref) {
  Agreement a;
  a.rays = ref.size();
  for (size_t i = 0; i < ref.size(); ++i) {
    const bool g = gpuHits[i].primRef != gpu::INVALID_INDEX;
    a.hits += ref[i].hit;
    if (!g && !ref[i].hit) {
      ++a.agree;
      continue;
    }
    if (g && ref[i].hit && gpuHits[i].primRef == ref[i].primRef) {
      double err = std::abs(double(gpuHits[i].t) - ref[i].t);
      double rel = err / std::max(ref[i].t, 1e-12);
      if (rel <= 1e-4 || err <= kAbsoluteT) {
        ++a.agree;
        // Relative error where t is not tiny; absolute near the origin (kAbsoluteT).
        if (ref[i].t >= 0.1) a.maxRelT = std::max(a.maxRelT, rel);
        else a.maxAbsNear = std::max(a.maxAbsNear, err);
        continue;
      }
    }
    ++a.mismatches;
    // CURTAIN_HF_DEBUG=1 prints the first mismatches (to tell float flips from walk bugs).
    if (std::getenv("CURTAIN_HF_DEBUG") && a.mismatches <= 8) {
      std::printf("  mismatch %zu: gpu %s t %.9g cell (%g, %g), oracle %s t %.9g grid (%.6f, %.6f)\n", i,
                  g ? "hit" : "miss", gpuHits[i].t, gpuHits[i].u, gpuHits[i].v, ref[i].hit ? "hit" : "miss",
                  ref[i].t, ref[i].u, ref[i].v);
    }
  }
  return a;
}

oracle::Ray toOracle(const gpu::TestRay& r) {
  return {glm::dvec3(r.origin), glm::normalize(glm::dvec3(r.direction))};
}

class HeightfieldGpu : public GpuTest {
 protected:
  std::vector<gpu::TestHit> gpuHits(const Scene& scene, const std::vector<gpu::TestRay>& rays) {
    auto tracer = RayBatchTracer::create(ctx(), scene);
    EXPECT_TRUE(tracer.ok()) << (tracer.ok() ? "" : tracer.error().message);
    if (!tracer.ok()) return {};
    return tracer.value()->closestHits(rays);
  }
  std::vector<oracle::Hit> oracleHits(const Scene& scene, const std::vector<gpu::TestRay>& rays) {
    oracle::Oracle o(scene);
    std::vector<oracle::Hit> ref(rays.size());
    parallelFor(rays.size(), [&](size_t i) { ref[i] = o.closestHit(toOracle(rays[i]), 0.0, INFINITY); });
    return ref;
  }
};

TEST_F(HeightfieldGpu, AgreesWithOracleOnEveryRaySet) {
  Scene scene = makeHeightfieldScene(fbmSamples(65, 11), 8.0f, 2.5f);
  std::vector<RaySet> sets = makeRaySets(scene, 5);
  std::vector<gpu::TestRay> all;
  for (const RaySet& s : sets) all.insert(all.end(), s.rays.begin(), s.rays.end());
  std::vector<oracle::Hit> ref = oracleHits(scene, all);
  for (bool quadtree : {true, false}) {
    scene.heightfields[0].minMaxQuadtree = quadtree;
    std::vector<gpu::TestHit> g = gpuHits(scene, all);
    ASSERT_EQ(g.size(), all.size());
    size_t offset = 0, totalMismatches = 0;
    for (const RaySet& s : sets) {
      std::vector<gpu::TestHit> gs(g.begin() + offset, g.begin() + offset + s.rays.size());
      std::vector<oracle::Hit> rs(ref.begin() + offset, ref.begin() + offset + s.rays.size());
      offset += s.rays.size();
      Agreement a = compare(gs, rs);
      totalMismatches += a.mismatches;
      std::printf("[heightfield agreement] quadtree %-3s %-32s %6zu rays (%6zu hit): %6zu agree, %3zu "
                  "mismatches, max rel t error %.2e (t >= 0.1), max abs %.1e (t < 0.1)\n",
                  quadtree ? "on" : "off", s.name.c_str(), a.rays, a.hits, a.agree, a.mismatches, a.maxRelT,
                  a.maxAbsNear);
      EXPECT_GT(a.hits, a.rays / 10) << s.name;
      EXPECT_LE(a.mismatches, a.rays / 1000) << s.name;
      EXPECT_LT(a.maxRelT, 1e-4) << s.name;
    }
    EXPECT_GE(all.size(), 100000u);
    EXPECT_LE(totalMismatches, all.size() / 10000 + 1) << "quadtree " << quadtree;
  }
}

TEST_F(HeightfieldGpu, QuadtreeChangesNoHit) {
  Scene on = makeHeightfieldScene(fbmSamples(129, 2), 8.0f, 3.0f, true);
  Scene off = on;
  off.heightfields[0].minMaxQuadtree = false;
  std::vector<gpu::TestRay> all;
  for (const RaySet& s : makeRaySets(on, 9)) all.insert(all.end(), s.rays.begin(), s.rays.end());
  std::vector<gpu::TestHit> a = gpuHits(on, all), b = gpuHits(off, all);
  ASSERT_EQ(a.size(), b.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    bool same = a[i].primRef == b[i].primRef &&
                (a[i].primRef == gpu::INVALID_INDEX || std::abs(a[i].t - b[i].t) <= 1e-5f * b[i].t);
    differ += !same;
  }
  std::printf("[heightfield quadtree] %zu of %zu rays differ with the quadtree on and off\n", differ, a.size());
  EXPECT_LE(differ, a.size() / 100000 + 1);
}

TEST_F(HeightfieldGpu, FlatFieldIsAPlane) {
  HeightSamples flat{9, 9, std::vector<float>(81, 0.5f)};
  Scene scene = makeHeightfieldScene(flat, 4.0f, 1.0f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.9f, 1.9f);
  std::vector<gpu::TestRay> rays;
  std::vector<double> want;
  for (int i = 0; i < 4000; ++i) {
    // From above or below toward a point of the plane inside the extent: t is the distance.
    glm::vec3 target(u(rng), 0.5f, u(rng));
    glm::vec3 o(u(rng), (i % 2 ? 3.0f : -2.0f) + 0.1f * u(rng), u(rng));
    glm::vec3 d = glm::normalize(target - o);
    rays.push_back({o, 0.0f, d, INFINITY});
    want.push_back((0.5 - double(o.y)) / double(d.y));
  }
  // In the plane and parallel to it, just above and below: never a hit.
  for (float dy : {0.0f, 1e-4f, -1e-4f}) {
    for (int i = 0; i < 300; ++i) {
      glm::vec3 o(u(rng), 0.5f + dy, u(rng));
      glm::vec3 d = glm::normalize(glm::vec3(u(rng), 0.0f, u(rng)));
      rays.push_back({o, 0.0f, d, INFINITY});
      want.push_back(-1.0);
    }
  }
  std::vector<gpu::TestHit> g = gpuHits(scene, rays);
  ASSERT_EQ(g.size(), rays.size());
  size_t bad = 0;
  double worst = 0.0;
  for (size_t i = 0; i < rays.size(); ++i) {
    if (want[i] < 0.0) {
      bad += g[i].primRef != gpu::INVALID_INDEX;
      continue;
    }
    if (g[i].primRef == gpu::INVALID_INDEX) { ++bad; continue; }
    double rel = std::abs(g[i].t - want[i]) / want[i];
    worst = std::max(worst, rel);
    bad += rel > 1e-5;
  }
  std::printf("[heightfield flat] %zu rays, %zu wrong, worst rel t error %.2e\n", rays.size(), bad, worst);
  EXPECT_EQ(bad, 0u);
}

TEST_F(HeightfieldGpu, SingleSaddleCell) {
  // h = u + v - 2uv over [0, 2]^2 (corners 0, 1, 1, 0): a hyperbolic paraboloid, the bilinear
  // patch at its most curved.
  HeightSamples cell{2, 2, {0.0f, 1.0f, 1.0f, 0.0f}};
  Scene scene = makeHeightfieldScene(cell, 2.0f, 1.0f);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<gpu::TestRay> vertical, slanted;
  for (int i = 0; i < 3000; ++i) {
    float x = -1.0f + 2.0f * u01(rng), z = -1.0f + 2.0f * u01(rng);
    vertical.push_back({glm::vec3(x, i % 2 ? 2.0f : -1.0f, z), 0.0f, glm::vec3(0, i % 2 ? -1.0f : 1.0f, 0), INFINITY});
  }
  for (int i = 0; i < 20000; ++i) {
    glm::vec3 o(-2.0f + 4.0f * u01(rng), -1.0f + 3.0f * u01(rng), -2.0f + 4.0f * u01(rng));
    slanted.push_back({o, 0.0f, unitVector(rng), INFINITY});
  }
  std::vector<gpu::TestHit> g = gpuHits(scene, vertical);
  size_t bad = 0;
  for (size_t i = 0; i < vertical.size(); ++i) {
    double uu = (vertical[i].origin.x + 1.0) / 2.0, vv = (vertical[i].origin.z + 1.0) / 2.0;
    double h = uu + vv - 2.0 * uu * vv;
    double want = std::abs(vertical[i].origin.y - h);
    bad += g[i].primRef == gpu::INVALID_INDEX || std::abs(g[i].t - want) > 1e-5 * (1.0 + want);
  }
  EXPECT_EQ(bad, 0u) << "vertical rays against the closed form";
  Agreement a = compare(gpuHits(scene, slanted), oracleHits(scene, slanted));
  std::printf("[heightfield single cell] %zu slanted rays (%zu hit): %zu mismatches, max rel t %.2e\n",
              a.rays, a.hits, a.mismatches, a.maxRelT);
  EXPECT_GT(a.hits, 1000u);
  EXPECT_LE(a.mismatches, a.rays / 2000);
}

TEST_F(HeightfieldGpu, NothingOutsideTheExtent) {
  // A steep slope h = 4u: its plane continues beyond the cell, the field does not.
  HeightSamples ramp{3, 3, {0, 2, 4, 0, 2, 4, 0, 2, 4}};
  Scene scene = makeHeightfieldScene(ramp, 2.0f, 1.0f);
  std::vector<gpu::TestRay> rays;
  for (int i = 0; i < 100; ++i) {
    float z = -0.99f + 0.0198f * i;
    // Down just beyond x = 1 (where the plane would be at y = 4), beside z = +-1, and toward the
    // plane's extension from the far side.
    rays.push_back({glm::vec3(1.001f, 6.0f, z), 0.0f, glm::vec3(0, -1, 0), INFINITY});
    rays.push_back({glm::vec3(z, 6.0f, 1.001f), 0.0f, glm::vec3(0, -1, 0), INFINITY});
    rays.push_back({glm::vec3(3.0f, 5.0f, z), 0.0f, glm::normalize(glm::vec3(-1.0f, 0.2f, 0)), INFINITY});
  }
  std::vector<gpu::TestHit> g = gpuHits(scene, rays);
  size_t hits = 0;
  for (const gpu::TestHit& h : g) hits += h.primRef != gpu::INVALID_INDEX;
  EXPECT_EQ(hits, 0u);
  // And just inside, every one hits.
  std::vector<gpu::TestRay> inside;
  for (int i = 0; i < 100; ++i) {
    inside.push_back({glm::vec3(0.999f, 6.0f, -0.99f + 0.0198f * i), 0.0f, glm::vec3(0, -1, 0), INFINITY});
  }
  size_t in = 0;
  for (const gpu::TestHit& h : gpuHits(scene, inside)) in += h.primRef != gpu::INVALID_INDEX;
  EXPECT_EQ(in, inside.size());
}

// The renderer's image of a lit terrain with a mirror and a glass sphere (shadows, reflections and
// refraction on and through the field) against the oracle's, as tests/gpu/test_image_vs_oracle.cpp.
TEST_F(HeightfieldGpu, ImageAgreesWithOracle) {
  Scene scene = makeHeightfieldScene(fbmSamples(33, 6), 8.0f, 2.0f);
  Material mirror = makeDiffuseMaterial(glm::vec3(0.05f), false);
  mirror.reflection = glm::vec3(0.8f);
  Material glass = makeDiffuseMaterial(glm::vec3(0.0f), false);
  glass.transmission = glm::vec3(0.9f);
  glass.reflection = glm::vec3(0.1f);
  glass.ior = 1.5f;
  scene.materials.push_back(mirror);
  scene.materials.push_back(glass);
  scene.materialNames.push_back("mirror");
  scene.materialNames.push_back("glass");
  scene.spheres.push_back(SphereDesc{glm::vec3(-1.5f, 2.6f, 0.5f), 0.8f, 1, glm::vec3(0.0f)});
  scene.spheres.push_back(SphereDesc{glm::vec3(1.4f, 2.4f, 1.5f), 0.7f, 2, glm::vec3(0.0f)});
  const uint32_t w = 96, h = 72, spp = 2;
  RenderOptions ro;
  ro.width = w;
  ro.height = h;
  ro.maxDepth = 6;
  auto renderer = Renderer::create(ctx(), scene, ro);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  for (uint32_t s = 0; s < spp; ++s) renderer.value()->addSamples(1);
  LinearImage gpuImage = renderer.value()->linearImage();
  oracle::TraceOptions to;
  to.maxDepth = ro.maxDepth;
  to.minContribution = ro.minContribution;
  auto ref = oracle::renderImage(scene, w, h, spp, makeStratified02Table(gpu::SAMPLE_TABLE_SIZE, 1), 1, to);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  size_t above = 0;
  double meanAbs = 0.0, maxAbs = 0.0;
  for (size_t i = 0; i < gpuImage.pixels.size(); ++i) {
    double worst = 0.0, sum = 0.0;
    for (int c = 0; c < 3; ++c) {
      double e = std::abs(double(gpuImage.pixels[i][c]) - ref->pixels[i][c]);
      sum += e;
      worst = std::max(worst, e);
    }
    maxAbs = std::max(maxAbs, worst);
    if (worst > 1e-3) ++above; else meanAbs += sum;
  }
  meanAbs /= 3.0 * std::max<size_t>(1, gpuImage.pixels.size() - above);
  const double fraction = double(above) / gpuImage.pixels.size();
  const RayCounts& rc = renderer.value()->rayCounts();
  std::printf("[heightfield image] %ux%u %u spp: %.3f%% pixels diverged (> 1e-3, max %.3f), mean |diff| "
              "of the rest %.2e; rays gpu/oracle reflected %llu/%llu refracted %llu/%llu shadow %llu/%llu\n",
              w, h, spp, 100.0 * fraction, maxAbs, meanAbs, (unsigned long long)rc.reflected,
              (unsigned long long)ref->stats.reflectedRays, (unsigned long long)rc.refracted,
              (unsigned long long)ref->stats.refractedRays, (unsigned long long)rc.shadow,
              (unsigned long long)ref->stats.shadowRays);
  std::filesystem::path out = outputDir("heightfield_image");
  (void)writeImage(out / "terrain_gpu.png", gpuImage);
  LinearImage refImage{w, h, {}};
  for (const glm::dvec3& p : ref->pixels) refImage.pixels.push_back(glm::vec3(p));
  (void)writeImage(out / "terrain_oracle.png", refImage);
  EXPECT_GT(rc.refracted, 100u);
  EXPECT_GT(rc.reflected, 100u);
  EXPECT_LT(meanAbs, 1e-5);
  EXPECT_LT(fraction, 0.01);
  EXPECT_NEAR(double(rc.shadow), double(ref->stats.shadowRays), 0.01 * ref->stats.shadowRays + 10);
}

}  // namespace
}  // namespace curtain::test
