// Rotational motion blur against a closed form (docs/distribution.md, "Motion"): a thin emissive
// bar turning about the view axis, rendered by the trace kernel from its keyframed motion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../gpu/gpu_fixture.h"
#include "core/motion.h"
#include "oracle/analytic_scenes.h"
#include "effect_scenes.h"
#include "render_support.h"

namespace curtain::test {
namespace {

constexpr double kPi = std::numbers::pi;

// Bar in the plane z = -1 facing the camera at the origin: radially from r0 to r1 along its
// object +X, width w, turned about +Z from -sweep / 2 to +sweep / 2 over the shutter [0, 1].
struct Bar {
  double r0 = 0.04, r1 = 0.46, w = 0.02, sweep = 0.5 * kPi;
};

Scene barScene(const Bar& bar, uint32_t segments) {
  Scene scene;
  scene.source = "<test: rotating bar>";
  scene.hasCamera = true;
  Material glow = makeDiffuseMaterial(glm::vec3(0.0f), true);
  glow.emission = glm::vec3(1.0f);
  const uint32_t m = oracle::addMaterial(scene, glow, "glow");
  const float h = float(bar.w / 2);
  // cross(v1 - v0, v3 - v0) = +Z: it faces the camera.
  oracle::addQuad(scene, {float(bar.r0), -h, 0.0f}, {float(bar.r1 - bar.r0), 0.0f, 0.0f},
                  {0.0f, 2.0f * h, 0.0f}, m);
  TrsTransform open, close;
  open.translation = close.translation = {0.0, 0.0, -1.0};
  open.rotation = glm::angleAxis(-bar.sweep / 2, glm::dvec3(0, 0, 1));
  close.rotation = glm::angleAxis(bar.sweep / 2, glm::dvec3(0, 0, 1));
  scene.instances.back().motionKeys = trsMotionKeys(open, close, segments);
  scene.camera.position = {0.0f, 0.0f, 0.0f};
  scene.camera.target = {0.0f, 0.0f, -1.0f};
  scene.camera.verticalFovRadians = float(2.0 * std::atan(0.5));  // the plane spans [-0.5, 0.5]
  scene.camera.shutterOpen = 0.0f;
  scene.camera.shutterClose = 1.0f;
  return scene;
}

// Over a ring a <= r <= b that the bar crosses whole, the blurred image's energy is the bar's
// area in the ring at every instant, w (b - a), and its angle phi = atan2(y, x) is uniform over
// the swept angle convolved with the bar's angular width w / r: var(phi) = sweep^2 / 12 +
// (w / r)^2 / 12, with energy uniform in r so <1 / r^2> = 1 / (a b). So the swept angle is
// sqrt(12 var - w^2 / (a b)) and the mean angle is 0.
struct RingMeasure {
  double energy = 0.0, meanPhi = 0.0, sweep = 0.0;
};
RingMeasure measureRing(const LinearImage& img, const Bar& bar, double a, double b) {
  const double pixel = 1.0 / img.height;  // plane units per pixel
  double e = 0.0, ePhi = 0.0, ePhi2 = 0.0;
  for (uint32_t y = 0; y < img.height; ++y) {
    for (uint32_t x = 0; x < img.width; ++x) {
      const double px = (x + 0.5) * pixel - 0.5, py = (y + 0.5) * pixel - 0.5;
      const double r = std::hypot(px, py);
      if (r < a || r > b) continue;
      const double v = img.pixels[size_t(y) * img.width + x].x * pixel * pixel;
      const double phi = std::atan2(py, px);
      e += v;
      ePhi += v * phi;
      ePhi2 += v * phi * phi;
    }
  }
  RingMeasure m;
  m.energy = e;
  m.meanPhi = ePhi / e;
  const double var = ePhi2 / e - m.meanPhi * m.meanPhi;
  m.sweep = std::sqrt(12.0 * var - bar.w * bar.w / (a * b));
  return m;
}

class RotationBlur : public GpuTest {};

TEST_F(RotationBlur, ThinBarSweepsItsAngle) {
  const Bar bar;
  const double a = 0.12, b = 0.40;
  const uint32_t size = 128, spp = 256;
  const uint32_t segments = segmentsForRotation(bar.sweep);
  EXPECT_EQ(segments, 18u);  // the chord rule of core/motion.h for a quarter turn
  RenderOptions ro;
  ro.width = ro.height = size;
  GpuRender g = renderGpu(ctx(), barScene(bar, segments), ro, spp, 32);
  ASSERT_FALSE(g.image.pixels.empty());
  saveImage("analytic", "rotation_sweep", g.image);
  const RingMeasure m = measureRing(g.image, bar, a, b);
  const double energy = bar.w * (b - a);
  std::printf("[analytic] rotating bar, %u segments: swept %.4f rad measured vs %.4f (relative "
              "%+.2e); ring energy %.5f vs w (b - a) = %.5f (relative %+.2e); mean angle %+.4f\n",
              segments, m.sweep, bar.sweep, m.sweep / bar.sweep - 1.0, m.energy, energy,
              m.energy / energy - 1.0, m.meanPhi);
  EXPECT_NEAR(m.sweep / bar.sweep, 1.0, 0.01);
  EXPECT_NEAR(m.energy / energy, 1.0, 0.02);
  EXPECT_NEAR(m.meanPhi, 0.0, 0.01);

  // One linear segment is a chord, not an arc: the bar slides inward at mid-shutter and its angle
  // moves non-uniformly, so the same measurement must see the difference (the test can fail).
  GpuRender chord = renderGpu(ctx(), barScene(bar, 1), ro, spp, 32);
  ASSERT_FALSE(chord.image.pixels.empty());
  const RingMeasure c = measureRing(chord.image, bar, a, b);
  std::printf("[analytic] rotating bar, 1 segment (chord): swept %.4f rad, ring energy %.5f\n",
              c.sweep, c.energy);
  EXPECT_GT(std::abs(c.sweep / bar.sweep - 1.0), 0.03);
}

double meanAbsDifference(const LinearImage& a, const LinearImage& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) sum += std::abs(double(a.pixels[i][c]) - double(b.pixels[i][c]));
  }
  return sum / (3.0 * double(a.pixels.size()));
}

// A sphere turning about its own axis fills the same place at every time, so its blurred image is
// the image at rest when its shading normals turn with it (docs/distribution.md, "Motion": carried
// by the triangle's frame). The interpolated normals of a 24 x 48 UV sphere are off the true ones by
// O(h^2) ~ 0.01 rad, its facet normals by O(h) ~ 0.07 rad: facet normals (the mesh without vertex
// normals; also what a turning smooth mesh got before its normals were carried) differ from the
// image at rest by many times more than carried ones (measured: 0.03x).
TEST_F(RotationBlur, TurningSmoothMeshLooksLikeTheMeshAtRest) {
  RenderOptions ro;
  ro.width = 96;
  ro.height = 72;
  const uint32_t spp = 64;
  const double quarter = 0.5 * kPi;
  GpuRender rest = renderGpu(ctx(), spinningSphereScene(0.0, true), ro, spp, 16);
  GpuRender turning = renderGpu(ctx(), spinningSphereScene(quarter, true), ro, spp, 16);
  GpuRender faceted = renderGpu(ctx(), spinningSphereScene(quarter, false), ro, spp, 16);
  ASSERT_FALSE(rest.image.pixels.empty() || turning.image.pixels.empty() || faceted.image.pixels.empty());
  saveImage("analytic", "turning_smooth_mesh", turning.image);
  saveImage("analytic", "turning_faceted_mesh", faceted.image);
  const double smooth = meanAbsDifference(turning.image, rest.image);
  const double flat = meanAbsDifference(faceted.image, rest.image);
  std::printf("[analytic] smooth sphere mesh turning a quarter turn vs at rest: mean |diff| %.2e; "
              "the faceted mesh turning vs at rest: %.2e (ratio %.3f)\n", smooth, flat, smooth / flat);
  EXPECT_LT(smooth, 0.25 * flat);
}

}  // namespace
}  // namespace curtain::test
