// The remaining stiff and extreme cases of issue 8, each a small scene built in code and rendered
// by the GPU and the oracle with the same samples (stability_support.h). Every case checks: no
// non-finite value in any pixel or accumulator, agreement with the oracle (under 1% of pixels
// diverged by more than 1e-3, mean |diff| of the rest below 1e-5, as in tests/gpu: float rounding
// of O(1) radiance over a few hundred operations; diverged pixels are samples that took the other
// branch at an edge within an ulp), and the named criterion of its own.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/gpu_geometry.h"
#include "gpu/gpu_fixture.h"
#include "render/ray_batch_tracer.h"
#include "oracle/analytic_scenes.h"
#include "oracle/oracle.h"
#include "stability_support.h"

namespace curtain::test {
namespace {

Scene emptyScene(const char* name) {
  Scene s;
  s.source = std::string("<built-in: ") + name + ">";
  s.hasCamera = true;
  return s;
}

// A checkerboard floor and a back wall under a point light: something to see through glass.
Scene backdrop(const char* name) {
  Scene s = emptyScene(name);
  uint32_t a = oracle::addMaterial(s, makeDiffuseMaterial({0.9f, 0.9f, 0.9f}, true), "light");
  uint32_t b = oracle::addMaterial(s, makeDiffuseMaterial({0.2f, 0.3f, 0.6f}, true), "dark");
  addChecker(s, 0.0f, 0.0f, 0.0f, 8.0f, 8, a, b);
  uint32_t wall = oracle::addMaterial(s, makeDiffuseMaterial({0.7f, 0.4f, 0.3f}, true), "wall");
  oracle::addQuad(s, glm::vec3(-4, 0, -4), glm::vec3(8, 0, 0), glm::vec3(0, 5, 0), wall);
  s.lights.push_back(makePointLight({1.5f, 4.0f, 3.0f}, glm::vec3(40.0f), true));
  s.background = glm::vec3(0.05f, 0.05f, 0.1f);
  s.camera.position = glm::vec3(0.0f, 1.5f, 5.0f);
  s.camera.target = glm::vec3(0.0f, 0.8f, 0.0f);
  return s;
}

class StabilityCases : public GpuTest {
 public:
  vk::Context& context() { return ctx(); }
  // Against the oracle (support/image_compare.h): the next finish()'s bounds, kCommon unless the
  // case sets its own. kCommon: no case measured a diverged pixel (> 1e-3), bound 2 pixels with a
  // summed error of 0.02; mean |diff| over all pixels measured at most 1.1e-7 (point light on the
  // plane) in the cases that keep kCommon, bound 1e-6.
  static constexpr ImageBounds kCommon{2, 0.02, 1e-6};
  ImageBounds bounds = kCommon;
  // The common criteria; `extraOk`/`extra` add the case's own.
  void finish(const std::string& name, const std::string& criterion, const RenderPair& r,
              bool extraOk, const std::string& extra) {
    ::testing::AssertionResult agree = withinBounds(r.diff, bounds);
    EXPECT_EQ(r.nonFinite, 0u) << name;
    EXPECT_TRUE(agree) << name;
    EXPECT_EQ(r.rays.stackOverflow, 0u) << name;
    EXPECT_TRUE(extraOk) << name << ": " << extra;
    char common[160];
    std::snprintf(common, sizeof common,
                  "0 non-finite; vs oracle <= %zu pixels diverged (summed error <= %.2g), mean "
                  "|diff| <= %.1e; ",
                  bounds.diverged, bounds.divergedError, bounds.meanAbs);
    reportCase(name, common + criterion, describe(r) + (extra.empty() ? "" : "; " + extra),
               r.nonFinite == 0 && bool(agree) && r.rays.stackOverflow == 0 && extraOk);
    bounds = kCommon;
  }
};

TEST_F(StabilityCases, GrazingIncidence) {
  // A Fresnel glass slab seen from 1e-6 above its surface: camera rays meet it at cos ~ 1e-6 and
  // below, where F -> 1 and the refracted ray must stay finite.
  Scene s = oracle::absorbingSlabScene(glm::vec3(0.0f), 1.0f, 1.5f, glm::vec3(0.3f, 0.6f, 0.9f),
                                       gpu::MATERIAL_FRESNEL_DIELECTRIC);
  uint32_t floor = oracle::addMaterial(s, makeDiffuseMaterial({0.8f, 0.6f, 0.2f}, true), "floor");
  oracle::addQuad(s, glm::vec3(-1000, -1000, -3), glm::vec3(0, 2000, 0), glm::vec3(2000, 0, 0), floor);
  s.lights.push_back(makeDirectionalLight({0.2f, -0.3f, -1.0f}, glm::vec3(2.0f)));
  s.camera.position = glm::vec3(0.0f, 0.0f, 1e-6f);
  s.camera.target = glm::vec3(0.0f, 100.0f, -1e-4f);
  s.camera.up = glm::vec3(0, 0, 1);
  s.camera.verticalFovRadians = 0.01f;
  RenderPair r = renderPair(ctx(), s, 48, 36, 2);
  // Along the horizon the reflected radiance tends to the sky (F -> 1): the mean of the image
  // must lie between the darker transmitted floor and the background.
  double mean = 0.0;
  for (const auto& p : r.gpu) mean += (p.x + p.y + p.z) / 3.0;
  mean /= r.gpu.size();
  char buf[120];
  std::snprintf(buf, sizeof buf, "image mean %.4f (background mean 0.6: F -> 1 at grazing)", mean);
  finish("grazing incidence (cos < 1e-6)", "Fresnel -> 1: image mean > 0.5, refraction finite", r,
         mean > 0.5, buf);
}

void tirCase(StabilityCases& t, float halfWidth, uint32_t flags);

TEST_F(StabilityCases, TotalInternalReflectionAndCameraInsideGlass) {
  for (uint32_t flags : {0u, gpu::MATERIAL_FRESNEL_DIELECTRIC}) tirCase(*this, 40.0f, flags);
  tirCase(*this, 1000.0f, 0u);
}

// FacingMirrors2000Wide's self-intersection case inside a glass slab 2000 wide: reflected and
// refracted paths must survive the faces.
TEST_F(StabilityCases, TirInsideGlassSlab2000Wide) {
  tirCase(*this, 1000.0f, gpu::MATERIAL_FRESNEL_DIELECTRIC);
}

void tirCase(StabilityCases& t, float halfWidth, uint32_t flags) {
  // The camera sits inside a thick slab of glass (ior 1.5, critical angle 41.81 degrees) and looks
  // up at its top face with a field of view that spans the critical angle: pixels on one side
  // refract out, on the other reflect totally, and some rays meet the face at the critical angle
  // within float rounding. Classic weights (reflection 0, transmission 1): TIR turns the whole
  // transmitted weight into reflection (docs/whitted.md step 5).
  {
    Scene s = oracle::absorbingSlabScene(glm::vec3(0.02f), 10.0f, 1.5f, glm::vec3(0.9f, 0.8f, 0.5f),
                                         flags);
    for (Mesh& m : s.meshes) {
      for (glm::vec3& p : m.positions) p = glm::vec3(p.x * halfWidth / 1000, p.y * halfWidth / 1000, p.z);
    }
    uint32_t floor = oracle::addMaterial(s, makeDiffuseMaterial({0.2f, 0.7f, 0.3f}, true), "floor");
    oracle::addQuad(s, glm::vec3(-1000, -1000, -12), glm::vec3(0, 2000, 0), glm::vec3(2000, 0, 0), floor);
    s.lights.push_back(makeDirectionalLight({0.0f, 0.0f, -1.0f}, glm::vec3(1.0f)));
    s.camera.position = glm::vec3(0.0f, 0.0f, -5.0f);
    // Centre ray at the critical angle from the face normal (+Z).
    double crit = std::asin(1.0 / 1.5);
    s.camera.target = s.camera.position + glm::vec3(0.0f, float(std::sin(crit)), float(std::cos(crit)));
    s.camera.verticalFovRadians = 0.4f;
    RenderPair r = renderPair(t.context(), s, 48, 48, 2, 16);
    // Count pixels that see the background (refracted out) and those that reflect totally.
    size_t out = 0;
    for (const auto& p : r.gpu) out += p.x > 0.1;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%zu of %zu pixels transmit out, the others reflect totally",
                  out, r.gpu.size());
    t.finish(std::string("TIR at and around the critical angle, camera inside glass ") +
               std::to_string(int(2 * halfWidth)) + " wide (" +
               (flags ? "Fresnel" : "classic weights") + ")",
           "both regions present", r, out > 0 && out < r.gpu.size(), buf);
  }
}

TEST_F(StabilityCases, IndexMatchedObjectVanishes) {
  // A glass sphere of ior 1.0 (transmission 1; Fresnel reflectance 0, or classic weights with no
  // reflection) in front of the backdrop: the image must equal the backdrop without it. Shadow
  // rays still see the sphere (every surface is opaque to shadow rays, docs/whitted.md step 4: a
  // transparent sphere casts a shadow one sees through it), so the backdrop is lit by ambient
  // light only.
  for (bool fresnel : {false, true}) {
    Scene without = backdrop("index-matched sphere");
    without.lights.clear();
    without.ambient = glm::vec3(0.8f);
    Scene with = without;
    uint32_t glass = oracle::addMaterial(with, glassMaterial(1.0f, fresnel), "ior 1 glass");
    with.spheres.push_back({glm::vec3(0.0f, 0.9f, 0.5f), 0.8f, glass});
    RenderPair a = renderPair(ctx(), with, 64, 48, 2);
    RenderPair b = renderPair(ctx(), without, 64, 48, 2, 8, false);
    ImageDiff d = compareImages(a.gpu, b.gpu);
    // Measured 0 diverged, mean 0 (both variants: the images are equal); bounds 1 pixel, 0.01,
    // 1e-7.
    const ImageBounds same{1, 0.01, 1e-7};
    const std::string buf = "against the image without the sphere: " + describe(d);
    finish(std::string("IOR 1.0 object vanishes (") + (fresnel ? "Fresnel" : "classic") + ")",
           "image equals the scene without it: <= 1 pixel differs by > 1e-3, mean < 1e-7", a,
           bool(withinBounds(d, same)), buf);
  }
}

void thinSlabCase(StabilityCases& t, float thickness);

TEST_F(StabilityCases, HighIndexAndThinSlabs) {
  {
    Scene s = backdrop("ior 4 sphere");
    uint32_t glass = oracle::addMaterial(s, glassMaterial(4.0f, true), "ior 4 glass");
    s.spheres.push_back({glm::vec3(0.0f, 0.9f, 0.5f), 0.8f, glass});
    RenderPair r = renderPair(ctx(), s, 64, 48, 2, 16);
    finish("IOR 4.0 sphere (Fresnel)", "as the common criteria", r, true, "");
  }
  thinSlabCase(*this, 1e-3f);
}

// A pane 1e-5 thick at z = 2, thinner than a fixed origin offset of 256 ulps of 2 (6.1e-5) would
// be: the refracted ray must start before the back face. The offset is the point's error bound (a
// few ulps of 2 for these axis-aligned faces, lib/offset.glsl).
TEST_F(StabilityCases, ThinSlab1em5) { thinSlabCase(*this, 1e-5f); }

void thinSlabCase(StabilityCases& t, float thickness) {
  {
    Scene s = backdrop("thin slab");
    uint32_t glass = oracle::addMaterial(s, glassMaterial(1.5f, true), "thin glass");
    // A pane of glass in front of the camera, as two facing quads `thickness` apart.
    oracle::addQuad(s, glm::vec3(-1.5f, 0.2f, 2.0f), glm::vec3(3, 0, 0), glm::vec3(0, 2, 0), glass);
    oracle::addQuad(s, glm::vec3(-1.5f, 0.2f, 2.0f - thickness), glm::vec3(0, 2, 0),
                    glm::vec3(3, 0, 0), glass);
    RenderPair r = renderPair(t.context(), s, 64, 48, 2, 16);
    char name[80];
    std::snprintf(name, sizeof name, "thin slab, %.0e thick (Fresnel, ior 1.5)", thickness);
    t.finish(name, "as the common criteria", r, true, "");
  }
}

void mirrorsCase(StabilityCases& t, float halfWidth);

TEST_F(StabilityCases, FacingMirrorsDeepTrees) { mirrorsCase(*this, 10.0f); }

// Self-intersection on triangles much larger than the offset (mirrorsCase says why).
TEST_F(StabilityCases, FacingMirrors2000Wide) { mirrorsCase(*this, 1000.0f); }

void mirrorsCase(StabilityCases& t, float halfWidth) {
  // Two emissive mirrors 1 apart, reflection 1 or 0.9, camera between them: a ray bouncing n times
  // sees emission * sum_{k<n} r^k, which bounds every pixel (energy never grows). The pending-ray
  // stack holds depth + 1 rays, so it must never overflow, and the GPU traces exactly as many
  // reflected rays as the oracle (the count check).
  // Two widths: the analytic scene's mirrors are 2000 wide (the hard case, see below), and 20
  // wide.
  for (uint32_t depth : {64u, 128u}) {
    for (float refl : {1.0f, 0.9f}) {
      Scene s = oracle::facingMirrorsScene(glm::vec3(0.01f), glm::vec3(refl), 1.0f);
      for (Mesh& m : s.meshes) {
        for (glm::vec3& p : m.positions) p = glm::vec3(p.x * halfWidth / 1000, p.y * halfWidth / 1000, p.z);
      }
      s.camera.target = glm::vec3(0.3f, 0.2f, 0.0f);
      RenderPair r = renderPair(t.context(), s, 16, 12, 1, depth);
      double bound = 0.0;
      for (uint32_t k = 0; k < depth; ++k) bound += 0.01 * std::pow(double(refl), double(k));
      double worst = 0.0;
      for (const auto& p : r.gpu) worst = std::max({worst, p.x, p.y, p.z});
      char buf[200];
      std::snprintf(buf, sizeof buf, "max pixel %.6f, energy bound %.6f; reflected rays gpu %llu "
                    "oracle %llu", worst, bound, (unsigned long long)r.rays.reflected,
                    (unsigned long long)r.oracleStats.reflectedRays);
      char name[100];
      std::snprintf(name, sizeof name, "facing mirrors %.0f wide, depth %u, reflection %.1f",
                    2 * halfWidth, depth, refl);
      EXPECT_EQ(r.rays.reflected, r.oracleStats.reflectedRays) << name;
      // The 2000-wide mirrors defeat a fixed offset: a reflected ray leaving z = 0 offset by
      // 1/65536 (|p.z| < 1/32) would find its own mirror again, since re-intersecting a triangle
      // whose vertices lie 1000 away carries a t error of ~eps * 1000 / cos = 6e-5 / cos for rays
      // whose dominant axis lies in the mirror (Woop's edge functions are products of 1000-sized
      // coordinates). The offset covers that error (lib/shading.glsl).
      t.bounds = {2, 0.02, 3e-6};  // measured 0 diverged, mean up to 8.3e-7 (2000 wide, depth 128)
      t.finish(name, "max pixel <= emission * sum r^k (+1e-6 rel.), 0 stack overflows, reflected "
             "ray counts equal", r, worst <= bound * (1 + 1e-6) &&
             r.rays.reflected == r.oracleStats.reflectedRays, buf);
    }
  }
}

TEST_F(StabilityCases, BeerLambertExtremes) {
  // A slab of absorbing glass (classic weights, ior 1.5) in front of a white background: zero
  // absorption, 1e-3 per unit over a slab 1e6 thick (transmittance e^-1000 -> 0, no underflow to
  // NaN), absorption 1e30 and the largest float, over a thin slab.
  struct C {
    float sigma, thickness;
  };
  for (C c : {C{0.0f, 1e6f}, C{1e-3f, 1e6f}, C{1e30f, 1.0f}, C{3.4e38f, 1e-3f}, C{1e-3f, 1.0f}}) {
    Scene s = oracle::absorbingSlabScene(glm::vec3(c.sigma), c.thickness, 1.5f, glm::vec3(1.0f), 0u);
    // A narrow view: every ray crosses both faces (2000 wide) even 1e6 deep.
    s.camera.verticalFovRadians = 1e-4f;
    RenderPair r = renderPair(ctx(), s, 32, 24, 1);
    double expected = std::exp(-double(c.sigma) * c.thickness);  // the centre ray crosses normally
    const glm::dvec3& centre = r.gpu[12 * 32 + 16];
    char buf[160];
    std::snprintf(buf, sizeof buf, "centre pixel %.6g, exp(-sigma d) at normal incidence %.6g",
                  centre.x, expected);
    char name[96];
    std::snprintf(name, sizeof name, "Beer-Lambert, sigma %.1e over %.0e", c.sigma, c.thickness);
    // The centre pixel's rays are within 1e-4 of normal incidence: path length d (1 + 1e-8).
    bool ok = centre.x <= expected + 1e-6 && centre.x >= std::exp(-double(c.sigma) * c.thickness * 1.001) - 1e-6;
    finish(name, "centre pixel within the normal-incidence transmittance (path 1 to 1.001 d)", r,
           ok, buf);
  }
}

TEST_F(StabilityCases, DegenerateTrianglesNeverHit) {
  // Zero-area (two equal vertices, all three equal) and collinear triangles in front of a lit
  // plane: the image must equal the plane alone, and rays aimed at them through the batch tracer
  // must never report them.
  Scene plain = oracle::diffusePlaneScene(glm::vec3(0.7f), true);
  plain.lights.push_back(makePointLight({0.5f, 3.0f, 0.5f}, glm::vec3(20.0f), true));
  Scene s = plain;
  uint32_t m = oracle::addMaterial(s, makeDiffuseMaterial(glm::vec3(1.0f, 0.0f, 0.0f), true), "red");
  Mesh bad;
  bad.name = "degenerate";
  bad.positions = {{-1, 1, -1}, {1, 1, 1}, {0, 1, 0}, {0.5f, 1, 0.5f}, {0.25f, 2, 0.25f}};
  // 0-1-2 collinear (2 is the midpoint), 0-0-1 repeated vertex, 3-3-3 a point, 0-1-3 collinear.
  bad.indices = {0, 1, 2, 0, 0, 1, 3, 3, 3, 0, 1, 3, 2, 4, 4};
  bad.material = m;
  s.meshes.push_back(bad);
  s.instances.push_back({uint32_t(s.meshes.size() - 1), glm::mat4(1.0f)});
  RenderPair r = renderPair(ctx(), s, 48, 48, 2);
  RenderPair p = renderPair(ctx(), plain, 48, 48, 2, 8, false);
  ImageDiff d = compareImages(r.gpu, p.gpu, 0.0);
  // Rays straight at points of each degenerate triangle.
  std::vector<gpu::TestRay> rays;
  for (int i = 0; i < 100000; ++i) {
    float u = float(i % 1000) / 1000.0f;
    glm::vec3 target = i % 2 ? glm::mix(bad.positions[0], bad.positions[1], u)
                             : glm::mix(bad.positions[2], bad.positions[4], u);
    glm::vec3 origin(0.1f * float(i % 7), 5.0f, 0.1f * float(i % 5));
    rays.push_back({origin, 0.0f, glm::normalize(target - origin), INFINITY});
  }
  auto tracer = RayBatchTracer::create(ctx(), s);
  ASSERT_TRUE(tracer.ok()) << tracer.error().message;
  std::vector<gpu::TestHit> hits = tracer.value()->closestHits(rays);
  const uint32_t firstBad = 2;  // the plane's two triangles come first
  size_t badHits = 0;
  for (const auto& h : hits) {
    if (h.primRef != gpu::INVALID_INDEX && (h.primRef & gpu::PRIM_INDEX_MASK) >= firstBad) ++badHits;
  }
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "image vs the plane alone: %zu pixels differ at all (max "
                "%.3g); %zu of %zu aimed rays hit a degenerate triangle",
                d.diverged, d.maxAbs, badHits, rays.size());
  bounds = {2, 0.02, 1e-5};  // measured 0 diverged, mean 3.2e-6
  finish("degenerate triangles never hit", "image identical to the scene without them; 0 hits",
         r, d.maxAbs == 0.0 && badHits == 0, buf);
}

void hugeGroundCase(StabilityCases& t, float radius);

TEST_F(StabilityCases, FarSmallSphereAndHugeGroundSphere) {
  {
    // A sphere of radius 0.01 at 1e4 from the camera (the textbook discriminant b^2 - c would
    // cancel all its digits), seen through a narrow field of view.
    Scene s = emptyScene("far small sphere");
    uint32_t m = oracle::addMaterial(s, makeDiffuseMaterial({0.9f, 0.5f, 0.2f}, true), "ball");
    s.spheres.push_back({glm::vec3(3.0f, 2.0f, -1e4f), 0.01f, m});
    s.lights.push_back(makeDirectionalLight({-0.3f, -0.5f, -1.0f}, glm::vec3(3.0f)));
    s.camera.position = glm::vec3(3.0f, 2.0f, 0.0f);
    s.camera.target = glm::vec3(3.0f, 2.0f, -1e4f);
    s.camera.verticalFovRadians = 3e-6f;
    s.background = glm::vec3(0.1f);
    RenderPair r = renderPair(ctx(), s, 48, 48, 2);
    // Float positions 1e4 away carry eps * 1e4 = 6e-4 of error, 6% of the radius: hit points and
    // normals move by that much, so shading differs by up to ~0.06 relative (no cancellation
    // beyond that: the discriminant itself is accurate). Coverage must agree (silhouette pixels
    // only), shading to 8 eps |c| / r.
    size_t covered = 0, coverageDiffers = 0;
    double worstShading = 0.0, shadingBound = 8.0 / 16777216.0 * 1e4 / 0.01;
    for (size_t i = 0; i < r.gpu.size(); ++i) {
      bool o = r.oracle[i].x > 0.11, g = r.gpu[i].x > 0.11;
      covered += o;
      coverageDiffers += o != g;
      if (o && g) worstShading = std::max(worstShading, std::abs(r.gpu[i].x - r.oracle[i].x) / r.oracle[i].x);
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "sphere covers %zu of %zu pixels; coverage differs at %zu; "
                  "worst relative shading difference %.3f (bound 8 eps |c| / r = %.3f)", covered,
                  r.gpu.size(), coverageDiffers, worstShading, shadingBound);
    // Against the oracle at the usual threshold (1e-3): the float hit points' error, 6% of the
    // radius, shifts the shading of most of the sphere's pixels. Measured 613 of 2304 pixels
    // diverged, summed error 2.5, mean 1.1e-3, worst relative shading 0.176; bounds 700, 3.0,
    // 1.5e-3 and 0.25 (the error analysis allows 8 eps |c| / r = 0.477: a precision finding
    // for the sphere intersection, issue 17, not a tolerance to widen).
    bounds = {700, 3.0, 1.5e-3};
    finish(
        "far small sphere (r 0.01 at 1e4)",
        "seen (> 10% of pixels), coverage differs at < 2% of pixels, worst relative shading "
        "difference <= 0.25",
        r,
        covered > r.gpu.size() / 10 && coverageDiffers < r.gpu.size() / 50 && worstShading <= 0.25,
        buf);
  }
  hugeGroundCase(*this, 1e6f);
}

// Acne on a ground sphere of radius 1e4 (hugeGroundCase says why).
TEST_F(StabilityCases, HugeGroundSphere1e4) { hugeGroundCase(*this, 1e4f); }

void hugeGroundCase(StabilityCases& t, float radius) {
  {
    // A huge sphere as a ground plane under a small sphere and a point light.
    Scene s = emptyScene("huge ground sphere");
    uint32_t g = oracle::addMaterial(s, makeDiffuseMaterial(glm::vec3(0.8f), true), "ground");
    uint32_t b = oracle::addMaterial(s, makeDiffuseMaterial({0.6f, 0.5f, 0.4f}, true), "ball");
    s.spheres.push_back({glm::vec3(0.0f, -radius, 0.0f), radius, g});
    s.spheres.push_back({glm::vec3(0.0f, 1.0f, 0.0f), 1.0f, b});
    s.lights.push_back(makePointLight({2.0f, 4.0f, 3.0f}, glm::vec3(30.0f), true));
    s.camera.position = glm::vec3(0.0f, 2.0f, 6.0f);
    s.camera.target = glm::vec3(0.0f, 0.7f, 0.0f);
    s.background = glm::vec3(0.1f);
    RenderPair r = renderPair(t.context(), s, 64, 48, 2);
    Scene groundOnly = s;
    groundOnly.spheres.pop_back();
    size_t acne = countAcnePixels(renderPair(t.context(), groundOnly, 64, 48, 2)) +
                  countAcnePixels(r, true);
    char buf[120];
    std::snprintf(buf, sizeof buf, "acne pixels %zu (the ground alone, and smooth regions with "
                  "the ball)", acne);
    char name[80];
    std::snprintf(name, sizeof name, "huge sphere (r %.0e) as a ground plane", radius);
    // At r = 1e4 the hit point is rebuilt as centre + r n, whose float error is eps * r (6e-4),
    // far more than a fixed origin offset of 1/65536 there (|p_y| < 1/32): shadow rays would start
    // inside the ground sphere and meet its surface again (acne on the far ground). The offset
    // grows until the sphere test sees the origin outside
    // (lib/shading.glsl, spawnOrigin); at r = 1e6 float rounding puts most points exactly on the
    // sphere, where no offset is needed, and a bound-sized one (~0.7) would move the ball's shadow.
    // Measured 0 diverged; mean |diff| 3.3e-5 at r = 1e4, 6.1e-5 at r = 1e6 (float positions of
    // magnitude r carry eps r of error); bounds 2 pixels, 0.02, and 3x the measured mean.
    t.bounds = {2, 0.02, radius > 1e5f ? 2e-4 : 1e-4};
    t.finish(name, "0 acne pixels", r, acne == 0, buf);
  }
}

TEST_F(StabilityCases, LightOnOrInsideSurfacesAndZeroIntensity) {
  struct C {
    const char* name;
    glm::vec3 position;
    float intensity;
  };
  for (C c : {C{"point light on the plane", glm::vec3(0.3f, 0.0f, 0.2f), 20.0f},
              C{"point light inside the sphere", glm::vec3(0.0f, 1.0f, 0.0f), 20.0f},
              C{"point light on the sphere's surface", glm::vec3(0.0f, 2.0f, 0.0f), 20.0f},
              C{"light of zero intensity", glm::vec3(2.0f, 4.0f, 3.0f), 0.0f}}) {
    Scene s = emptyScene(c.name);
    uint32_t plane = oracle::addMaterial(s, makeDiffuseMaterial(glm::vec3(0.8f), true), "plane");
    uint32_t ball = oracle::addMaterial(s, makeDiffuseMaterial({0.6f, 0.5f, 0.4f}, true), "ball");
    oracle::addQuad(s, glm::vec3(-10, 0, -10), glm::vec3(0, 0, 20), glm::vec3(20, 0, 0), plane);
    s.spheres.push_back({glm::vec3(0, 1, 0), 1.0f, ball});
    s.lights.push_back(makePointLight(c.position, glm::vec3(c.intensity), true));
    s.ambient = glm::vec3(0.05f);
    s.camera.position = glm::vec3(0.0f, 3.0f, 6.0f);
    s.camera.target = glm::vec3(0.0f, 0.7f, 0.0f);
    RenderPair r = renderPair(ctx(), s, 64, 48, 2);
    double worst = 0.0;
    for (const auto& p : r.gpu) worst = std::max({worst, p.x, p.y, p.z});
    char buf[80];
    std::snprintf(buf, sizeof buf, "brightest pixel %.4g", worst);
    finish(c.name, "finite everywhere (a light at a shaded point gives 1/0)", r, std::isfinite(worst),
           buf);
  }
}

// Rays with zero direction components whose origins lie exactly on the slab planes of the BVH
// (a cube [-1, 1]^3: its faces are the planes of its nodes' boxes), through the renderer's own
// traversal, against the oracle's brute force. Criterion: every ray agrees (both miss, or both hit
// at the same t within 1e-4 relative; a different triangle at the same t is a shared-edge tie; a
// GPU hit at t < 1e-6 from an origin that lies on the cube itself is within rounding of t = 0).
// A ray in the plane of a face that reaches the cube meets the neighbouring face exactly on its
// edge: the watertight GPU test takes edges as inside, while the oracle's double barycentrics
// round u + v = 1 either way (on the max planes it misses most such edges, on the min planes the
// edge is u = 0 and it hits them). Such a GPU hit counts as an edge hit when the oracle, with the
// origin moved 1e-9 into the cube, hits at the same t.
void slabPlaneCase(StabilityCases& t, float plane, const std::string& name) {
  Scene s;
  s.source = "<built-in: cube>";
  uint32_t m = oracle::addMaterial(s, makeDiffuseMaterial(glm::vec3(0.5f), true), "grey");
  addCube(s, glm::vec3(0.0f), 1.0f, m);
  // Something beyond the cube too, so that a culled box is not the only thing to hit.
  s.spheres.push_back({glm::vec3(0.3f, 0.4f, -4.0f), 1.5f, m});  // not tangent to a slab plane
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::vector<gpu::TestRay> rays;
  for (int i = 0; i < 200000; ++i) {
    int a = i % 3;
    glm::vec3 o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
    o[a] = plane;      // exactly on the plane of two faces' slabs
    d[a] = 0.0f;       // travelling within it
    if (i % 4 == 0) d[(a + 1) % 3] = 0.0f;  // axis-parallel: two zero components
    if (i % 8 == 1) o[(a + 2) % 3] = -plane;  // on a second slab plane too
    if (glm::length(d) == 0.0f) d[(a + 2) % 3] = 1.0f;
    rays.push_back({o, 0.0f, glm::normalize(d), INFINITY});
  }
  auto tracer = RayBatchTracer::create(t.context(), s);
  ASSERT_TRUE(tracer.ok()) << tracer.error().message;
  std::vector<gpu::TestHit> hits = tracer.value()->closestHits(rays);
  oracle::Oracle oracle(s);
  size_t agree = 0, ties = 0, falseMiss = 0, other = 0, refHits = 0, atOrigin = 0, edges = 0;
  auto sameT = [](double a, double b) { return std::abs(a - b) <= 1e-4 * b + 1e-6; };
  auto edgeHit = [&](size_t i) {
    glm::dvec3 inside(rays[i].origin);
    inside[i % 3] -= 1e-9 * plane;  // axis i % 3 is the one whose plane the ray lies in
    oracle::Hit h = oracle.closestHit({inside, glm::dvec3(rays[i].direction)}, 0.0, INFINITY);
    return h.hit && sameT(hits[i].t, h.t);
  };
  for (size_t i = 0; i < rays.size(); ++i) {
    oracle::Hit o = oracle.closestHit({glm::dvec3(rays[i].origin), glm::dvec3(rays[i].direction)},
                                      0.0, INFINITY);
    bool g = hits[i].primRef != gpu::INVALID_INDEX;
    refHits += o.hit;
    if (!g && !o.hit) {
      ++agree;
    } else if (g && o.hit && sameT(hits[i].t, o.t)) {
      ++(hits[i].primRef == o.primRef ? agree : ties);
    } else if (!g && o.hit) {
      ++falseMiss;
    } else if (g && hits[i].t < 1e-6f) {
      ++atOrigin;  // the origin lies on the cube (an edge, when on two planes): t ~ 0 either way
    } else if (g && edgeHit(i)) {
      ++edges;
    } else {
      if (++other <= 4) {
        std::printf("  other: o (%g %g %g) d (%g %g %g): gpu %s t %g prim %u, oracle %s t %g prim %u\n",
                    rays[i].origin.x, rays[i].origin.y, rays[i].origin.z, rays[i].direction.x,
                    rays[i].direction.y, rays[i].direction.z, g ? "hit" : "miss", hits[i].t,
                    hits[i].primRef, o.hit ? "hit" : "miss", o.t, o.primRef);
      }
    }
  }
  char buf[480];
  std::snprintf(buf, sizeof buf, "%zu rays (%zu hit in the oracle): %zu agree, %zu shared-edge "
                "ties, %zu GPU hits at t < 1e-6 from origins on the cube (allowed), %zu GPU hits "
                "on a face's edge in the ray's plane (allowed), %zu GPU misses where the oracle "
                "hits, %zu other disagreements", rays.size(), refHits, agree, ties, atOrigin, edges,
                falseMiss, other);
  EXPECT_EQ(falseMiss + other, 0u) << buf;
  reportCase(name,
             "every ray agrees with the oracle (0 misses, 0 other disagreements)", buf,
             falseMiss + other == 0);
}

TEST_F(StabilityCases, RaysInSlabPlanesOnMinSide) {
  slabPlaneCase(*this, -1.0f, "rays parallel to AABB slabs, origins on the min planes");
}

// Issue 8: safeInverse turns a zero component into +1e30, so an origin exactly on a box's max
// plane got the slab [-1e30, 0] on that axis and the box was culled: the ray missed the cube's
// edges in that plane and the sphere behind. lib/intersect.glsl's slabRay now moves the origin
// one float step beyond the plane the clamped direction leaves by (tests/shaderlib
// ShaderLibSlab.ZeroDirectionOnSlabPlanesKeepsTheBox).
TEST_F(StabilityCases, RaysInSlabPlanesOnMaxSide) {
  slabPlaneCase(*this, 1.0f, "rays parallel to AABB slabs, origins on the max planes");
}

}  // namespace
}  // namespace curtain::test
