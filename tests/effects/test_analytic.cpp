// Distribution effects against closed forms (design.md §4, analytic scenes), rendered by the trace
// kernel: the irradiance of a disk light and of a sphere light, the thin lens's circle of confusion
// and a motion streak.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "../gpu/gpu_fixture.h"
#include "effect_scenes.h"
#include "oracle/analytic_scenes.h"
#include "oracle/camera.h"
#include "render_support.h"

namespace curtain::test {
namespace {

constexpr double kPi = std::numbers::pi;

// Irradiance at a point on a plane parallel to a uniform disk of radiance L and radius r, at
// height h below the disk's plane and distance rho from its axis: L times the configuration factor
// of a differential element to a parallel disk (Howell, "A Catalog of Radiation Heat Transfer
// Configuration Factors", element to parallel disk, off axis), pi L F with
// F = (1 - (h^2 + rho^2 - r^2) / sqrt((h^2 + rho^2 + r^2)^2 - 4 r^2 rho^2)) / 2.
// On the axis it is the E = pi L r^2 / (r^2 + h^2).
double diskIrradiance(double L, double r, double h, double rho) {
  const double a = h * h + rho * rho;
  return kPi * L * 0.5 * (1.0 - (a - r * r) / std::sqrt((a + r * r) * (a + r * r) - 4.0 * r * r * rho * rho));
}

// A grey normalised Lambertian plane (y = 0, 10 units wide) under a disk light facing down,
// seen straight down from height 5 with a field of view of half-width tanHalf.
Scene diskLitPlane(double albedo, double L, double r, double h, double tanHalf) {
  Scene scene;
  scene.source = "<test: disk-lit plane>";
  scene.hasCamera = true;
  uint32_t m = oracle::addMaterial(scene, makeDiffuseMaterial(glm::vec3(float(albedo)), true), "plane");
  oracle::addQuad(scene, {-5.0f, 0.0f, -5.0f}, {0.0f, 0.0f, 10.0f}, {10.0f, 0.0f, 0.0f}, m);
  scene.lights.push_back(makeAreaLight(gpu::LIGHT_DISK, {0.0f, float(h), 0.0f}, float(r), glm::vec3(float(L))));
  scene.camera.position = {0.0f, 5.0f, 0.0f};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  scene.camera.verticalFovRadians = float(2.0 * std::atan(tanHalf));
  return scene;
}

// Per-pixel batch means of a progressive render: `batches` dispatches of `perBatch` samples,
// each batch's mean recovered from the running means (random sampler: the batches are independent,
// so their spread estimates each pixel's standard error).
struct BatchStats {
  std::vector<double> mean, standardError;  // grey (channel 0), per pixel
  SampleTables tables;
};
BatchStats renderBatches(vk::Context& ctx, const Scene& scene, const RenderOptions& ro,
                         uint32_t batches, uint32_t perBatch) {
  BatchStats out;
  auto r = Renderer::create(ctx, scene, ro);
  EXPECT_TRUE(r.ok()) << r.error().message;
  if (!r.ok()) return out;
  const size_t n = size_t(ro.width) * ro.height;
  std::vector<double> sum(n, 0.0), sumSq(n, 0.0), previous(n, 0.0);
  for (uint32_t k = 1; k <= batches; ++k) {
    r.value()->addSamples(perBatch);
    LinearImage img = r.value()->linearImage();
    for (size_t i = 0; i < n; ++i) {
      const double running = double(img.pixels[i].x) * k;  // sum of the batch means so far
      const double batch = running - previous[i];
      previous[i] = running;
      sum[i] += batch;
      sumSq[i] += batch * batch;
    }
  }
  out.mean.resize(n);
  out.standardError.resize(n);
  for (size_t i = 0; i < n; ++i) {
    out.mean[i] = sum[i] / batches;
    const double var = std::max(0.0, (sumSq[i] - batches * out.mean[i] * out.mean[i]) / (batches - 1));
    out.standardError[i] = std::sqrt(var / batches);
  }
  out.tables = r.value()->sampleTables();
  return out;
}

// Every pixel of a 32x32 view (random sampler, 64 batches of 16 samples) of a grey Lambertian
// plane at y = 0 against albedo / pi * E(p), E the closed-form irradiance at the plane point p,
// averaged over the pixel's own sample positions (so only the light samples are random). Each
// pixel's t = (mean - expected) / se over the 64 batches must stay within the Bonferroni-style
// bound: |t| > 4.5 has probability ~3e-5 per pixel under Student's t with 63 degrees of freedom,
// so at most 2 of 1024 pixels (P(>= 3) ~ 5e-6); and the mean t, ~N(0, 1/1024) when unbiased,
// must stay within 4 / sqrt(1024).
void expectPixelsMatchIrradiance(vk::Context& ctx, const Scene& scene, const char* name,
                                 double albedo,
                                 const std::function<double(glm::dvec3)>& irradiance) {
  const uint32_t batches = 64, perBatch = 16;
  RenderOptions ro;
  ro.sampler = sampling::SamplerKind::Random;
  ro.seed = 5;
  ro.width = ro.height = 32;
  BatchStats b = renderBatches(ctx, scene, ro, batches, perBatch);
  ASSERT_FALSE(b.mean.empty());
  auto cam = oracle::makeCameraModel(scene.camera, ro.width, ro.height);
  ASSERT_TRUE(cam.ok());
  const uint32_t spp = batches * perBatch;
  uint32_t outliers = 0;
  double sumT = 0.0, worstT = 0.0, worstRel = 0.0;
  for (uint32_t y = 0; y < ro.height; ++y) {
    for (uint32_t x = 0; x < ro.width; ++x) {
      double expected = 0.0;
      for (uint32_t s = 0; s < spp; ++s) {
        glm::dvec2 sub(samplePoint(b.tables, gpu::SAMPLE_DIM_PIXEL, 0, 0, x, y, s));
        oracle::Ray ray = *oracle::cameraRay(cam.value(), x, y, sub, glm::dvec2(0.5));
        glm::dvec3 p = ray.origin - (ray.origin.y / ray.direction.y) * ray.direction;
        expected += irradiance(p);
      }
      expected *= albedo / kPi / spp;
      const size_t i = size_t(y) * ro.width + x;
      const double t = (b.mean[i] - expected) / b.standardError[i];
      sumT += t;
      worstT = std::max(worstT, std::abs(t));
      worstRel = std::max(worstRel, std::abs(b.mean[i] / expected - 1.0));
      outliers += std::abs(t) > 4.5;
    }
  }
  const double meanT = sumT / (ro.width * ro.height);
  std::printf(
      "[analytic] %s: mean t %+.3f, worst |t| %.2f, %u pixels with |t| > 4.5, worst "
      "relative pixel error %.2e at %u spp\n",
      name, meanT, worstT, outliers, worstRel, spp);
  EXPECT_LE(outliers, 2u) << name;
  EXPECT_LT(std::abs(meanT), 4.0 / 32.0) << name;
}

class Analytic : public GpuTest {};

TEST_F(Analytic, DiskLightIrradiance) {
  const double albedo = 0.6, L = 2.0, r = 0.5, h = 1.0;
  const uint32_t batches = 64, perBatch = 16;
  RenderOptions ro;
  ro.sampler = sampling::SamplerKind::Random;
  ro.seed = 5;

  // (1) On the axis: a 16x16 view of the disk rho < 0.006 around the axis, where E departs from
  // its axis value by a relative (rho/h)^2-order ~3e-5, far below the standard error. The pooled
  // mean of every pixel's batches estimates albedo / pi * E(0) = albedo L r^2 / (r^2 + h^2).
  {
    ro.width = ro.height = 16;
    BatchStats b = renderBatches(ctx(), diskLitPlane(albedo, L, r, h, 0.0012), ro, batches, perBatch);
    ASSERT_FALSE(b.mean.empty());
    double mean = 0.0, se2 = 0.0;
    for (size_t i = 0; i < b.mean.size(); ++i) {
      mean += b.mean[i];
      se2 += b.standardError[i] * b.standardError[i];
    }
    mean /= double(b.mean.size());
    const double se = std::sqrt(se2) / double(b.mean.size());
    const double expected = albedo / kPi * kPi * L * r * r / (r * r + h * h);
    std::printf("[analytic] disk light on the axis: E = pi L r^2/(r^2+h^2) = %.6f; pixel radiance "
                "%.6f measured vs %.6f expected (relative %+.2e, standard error %.1e, z = %+.2f)\n",
                kPi * L * r * r / (r * r + h * h), mean, expected, mean / expected - 1.0,
                se / expected, (mean - expected) / se);
    EXPECT_LT(std::abs(mean - expected), 4.0 * se);
    EXPECT_LT(se / expected, 2e-3);  // the test has the power to see a 1% error
  }

  // (2) Off the axis, every pixel of a 32x32 view of |x|, |z| < 0.6.
  expectPixelsMatchIrradiance(
      ctx(), diskLitPlane(albedo, L, r, h, 0.12), "disk light off the axis", albedo,
      [&](glm::dvec3 p) { return diskIrradiance(L, r, h, std::hypot(p.x, p.z)); });
}

// Irradiance at a point of a plane from a uniform sphere of radiance L and radius r whose centre
// lies at distance d, at angle theta from the plane's normal, while the whole sphere is above
// the horizon (d cos theta >= r): the sphere subtends a cone of half-angle asin(r / d), whose
// projected solid angle is pi (r / d)^2 cos theta (Howell's catalog, element to sphere), so
// E = pi L (r / d)^2 cos theta. Independent of the area-light pdf of docs/distribution.md.
TEST_F(Analytic, SphereLightIrradiance) {
  // Centre 1.5 to the side at height 1.2 (every plane point sees the whole sphere, h > r), out
  // of the camera's view of |x|, |z| < 0.6.
  const double albedo = 0.6, L = 2.0, r = 0.4, h = 1.2, side = 1.5;
  Scene scene = diskLitPlane(albedo, L, r, h, 0.12);
  scene.lights[0] = makeAreaLight(gpu::LIGHT_SPHERE, {float(side), float(h), 0.0f}, float(r),
                                  glm::vec3(float(L)));
  expectPixelsMatchIrradiance(ctx(), scene, "sphere light", albedo, [&](glm::dvec3 p) {
    const glm::dvec3 toCentre = glm::dvec3(side, h, 0.0) - p;
    const double d = glm::length(toCentre);
    return kPi * L * (r / d) * (r / d) * (toCentre.y / d);
  });
}

// Intensity moments of an image about its centroid, in pixel units (pixel centres at i + 0.5).
struct Moments {
  double total = 0.0, cx = 0.0, cy = 0.0, xx = 0.0, yy = 0.0;
};
Moments moments(const LinearImage& img) {
  Moments m;
  for (uint32_t y = 0; y < img.height; ++y) {
    for (uint32_t x = 0; x < img.width; ++x) {
      const double v = img.pixels[size_t(y) * img.width + x].x;
      m.total += v;
      m.cx += v * (x + 0.5);
      m.cy += v * (y + 0.5);
    }
  }
  m.cx /= m.total;
  m.cy /= m.total;
  for (uint32_t y = 0; y < img.height; ++y) {
    for (uint32_t x = 0; x < img.width; ++x) {
      const double v = img.pixels[size_t(y) * img.width + x].x;
      m.xx += v * (x + 0.5 - m.cx) * (x + 0.5 - m.cx);
      m.yy += v * (y + 0.5 - m.cy) * (y + 0.5 - m.cy);
    }
  }
  m.xx /= m.total;
  m.yy /= m.total;
  // Sheppard's correction: box-filtered pixels see a smooth density's variance less 1/12 per axis.
  m.xx += 1.0 / 12.0;
  m.yy += 1.0 / 12.0;
  return m;
}

// A small emissive sphere (radiance 1, nothing else in the scene) for the lens and motion tests.
Scene emitterScene(glm::vec3 centre, float radius, glm::vec3 velocity, double tanHalf) {
  Scene scene;
  scene.source = "<test: emitter>";
  scene.hasCamera = true;
  Material glow = makeDiffuseMaterial(glm::vec3(0.0f), true);
  glow.emission = glm::vec3(1.0f);
  scene.spheres.push_back({centre, radius, oracle::addMaterial(scene, glow, "glow"), velocity});
  scene.camera.position = {0.0f, 0.0f, 0.0f};
  scene.camera.target = {0.0f, 0.0f, -1.0f};
  scene.camera.verticalFovRadians = float(2.0 * std::atan(tanHalf));
  return scene;
}

// Thin lens (docs/distribution.md): the ray from lens point l (|l| <= R) toward the point F where
// the pinhole ray of image point q meets the focus plane z = f. A point P on the axis at depth d is
// seen where the line from l through P meets that plane: F = l (1 - f/d), i.e. at image-plane
// (tan) coordinate q = F / f = l (1/f - 1/d). As l covers the lens, q covers a uniform disk of
// radius a = R |1/f - 1/d| = R |d - f| / (f d): the circle of confusion. In pixels (H rows spanning
// 2 tan(fov/2)) its diameter is 2 R |d - f| / (f d) * H / (2 tan(fov/2)) -- equivalently the blur
// disk 2 R |d - f| / d wide on the focus plane, which spans 2 f tan(fov/2) over H pixels. A sphere
// of radius rho adds its own disk of radius b = tan(asin(rho / d)); second moments of a
// convolution add, and a uniform disk of radius a has <r^2> = a^2 / 2, so the image has
// <r^2> = (a^2 + b^2) / 2 and the measured radius is sqrt(2 <r^2> - b^2).
TEST_F(Analytic, ThinLensCircleOfConfusion) {
  const double R = 0.1, f = 2.0, d = 4.0, rho = 0.0125, tanHalf = 0.05;
  const uint32_t size = 64, spp = 1024;
  const double pixelsPerTan = size / (2.0 * tanHalf);
  Scene scene = emitterScene({0.0f, 0.0f, float(-d)}, float(rho), glm::vec3(0.0f), tanHalf);
  scene.camera.projection = gpu::CAMERA_THIN_LENS;
  scene.camera.lensRadius = float(R);
  scene.camera.focusDistance = float(f);
  RenderOptions ro;
  ro.width = ro.height = size;
  GpuRender g = renderGpu(ctx(), scene, ro, spp, 64);
  ASSERT_FALSE(g.image.pixels.empty());
  saveImage("analytic", "circle_of_confusion", g.image);
  Moments m = moments(g.image);
  const double b = std::tan(std::asin(rho / d)) * pixelsPerTan;
  const double measured = 2.0 * std::sqrt(2.0 * (m.xx + m.yy) - b * b);
  const double expected = 2.0 * R * std::abs(d - f) / (f * d) * pixelsPerTan;
  std::printf("[analytic] thin lens R %.2f, focus %.1f, point at %.1f: circle of confusion %.3f px "
              "measured vs %.3f px = 2 R |d - f| / (f d) * H / (2 tan(fov/2)) (relative %+.2e); "
              "centroid (%.2f, %.2f)\n",
              R, f, d, measured, expected, measured / expected - 1.0, m.cx, m.cy);
  EXPECT_NEAR(measured / expected, 1.0, 0.02);
  EXPECT_NEAR(m.cx, size / 2.0, 0.25);
  EXPECT_NEAR(m.cy, size / 2.0, 0.25);
  // The disk is round: equal spread along both axes.
  EXPECT_NEAR(m.xx / m.yy, 1.0, 0.03);
}

// A sphere moving at velocity v parallel to the image plane at depth z, over the shutter
// [open, close]: its centre's image moves uniformly (x/z is linear in x) along a segment of
// l = |v| (close - open) / z tan units. The image is that segment convolved with the sphere's disk
// of radius b: along the motion <x^2> = l^2 / 12 + b^2 / 4 (a uniform segment's and a uniform
// disk's marginal variance), across it <y^2> = b^2 / 4. So the streak length is
// sqrt(12 (<x^2> - b^2 / 4)), and the centroid sits where the centre is at mid-shutter.
TEST_F(Analytic, MotionStreakLength) {
  const double z = 4.0, rho = 0.05, tanHalf = 0.1, open = 0.5, close = 1.5, speed = 0.3;
  const uint32_t width = 96, height = 64, spp = 512;
  const double pixelsPerTan = height / (2.0 * tanHalf);
  // Centred at mid-shutter: x(t) = -0.3 + 0.3 t is 0 at t = 1.
  Scene scene = emitterScene({float(-speed), 0.0f, float(-z)}, float(rho), {float(speed), 0.0f, 0.0f},
                             tanHalf);
  scene.camera.shutterOpen = float(open);
  scene.camera.shutterClose = float(close);
  RenderOptions ro;
  ro.width = width;
  ro.height = height;
  GpuRender g = renderGpu(ctx(), scene, ro, spp, 64);
  ASSERT_FALSE(g.image.pixels.empty());
  saveImage("analytic", "motion_streak", g.image);
  Moments m = moments(g.image);
  const double b = std::tan(std::asin(rho / z)) * pixelsPerTan;
  const double measured = std::sqrt(12.0 * (m.xx - b * b / 4.0));
  const double expected = speed * (close - open) / z * pixelsPerTan;
  std::printf("[analytic] motion streak: %.3f px measured vs %.3f px = |v| (close - open) / z * "
              "H / (2 tan(fov/2)) (relative %+.2e); across it sigma %.3f px vs %.3f px; centroid "
              "(%.2f, %.2f)\n",
              measured, expected, measured / expected - 1.0, std::sqrt(m.yy), b / 2.0, m.cx, m.cy);
  EXPECT_NEAR(measured / expected, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(m.yy), b / 2.0, 0.05 * b / 2.0);
  EXPECT_NEAR(m.cx, width / 2.0, 0.25);
  EXPECT_NEAR(m.cy, height / 2.0, 0.25);
}

// Known directions through each all-around projection. An emitter (angular radius 0.1 rad, a
// few pixels) placed in a chosen direction from a camera at the origin looking down -z with +y
// up (so right = +x) must be seen in that direction: the mean of the pixels' directions, each
// weighted by its radiance times the solid angle it covers, is the axis of the emitter's cap.
// Each pixel's direction comes from the projection's own geometry, written here: equidistant
// fisheye and dome, angle theta = r (fov / 2) from the forward axis at r of the image's
// half-height, azimuth phi about it; equirectangular, phi = 2 pi (u - 1/2) about up from forward
// and theta = pi v from up.
struct Projection {
  uint32_t kind;
  double fov;  // fisheye and dome: full field of view
  uint32_t width, height;
  // The direction through continuous pixel coordinates (px, py) (0..width, 0..height).
  glm::dvec3 direction(double px, double py) const {
    const glm::dvec3 forward(0, 0, -1), right(1, 0, 0), up(0, 1, 0);
    if (kind == gpu::CAMERA_EQUIRECTANGULAR) {
      const double phi = 2 * kPi * (px / width - 0.5), theta = kPi * py / height;
      return std::sin(theta) * std::sin(phi) * right + std::cos(theta) * up +
             std::sin(theta) * std::cos(phi) * forward;
    }
    const double x = (2 * px / width - 1) * double(width) / height, y = 1 - 2 * py / height;
    const double theta = std::hypot(x, y) * fov / 2, phi = std::atan2(y, x);
    return std::cos(theta) * forward +
           std::sin(theta) * (std::cos(phi) * right + std::sin(phi) * up);
  }
  // Solid angle of the pixel around (px, py), from the derivatives of direction().
  double solidAngle(double px, double py) const {
    const glm::dvec3 dx = direction(px + 0.5, py) - direction(px - 0.5, py);
    const glm::dvec3 dy = direction(px, py + 0.5) - direction(px, py - 0.5);
    return glm::length(glm::cross(dx, dy));
  }
};

TEST_F(Analytic, AllAroundProjectionsSeeKnownDirections) {
  struct Case {
    const char* name;
    Projection projection;
    double theta, phi;  // the emitter's direction: angle from the forward axis and azimuth
  };
  const double deg = kPi / 180.0;
  for (const Case& c :
       {Case{"fisheye 220, 60 deg off axis",
             {gpu::CAMERA_FISHEYE, 220 * deg, 64, 64},
             60 * deg,
             30 * deg},
        Case{"fisheye 220, 100 deg off axis",
             {gpu::CAMERA_FISHEYE, 220 * deg, 64, 64},
             100 * deg,
             -140 * deg},
        Case{"dome, 45 deg off axis", {gpu::CAMERA_DOME, kPi, 64, 64}, 45 * deg, 120 * deg},
        Case{"equirectangular",
             {gpu::CAMERA_EQUIRECTANGULAR, kPi, 128, 64},
             70 * deg,
             -120 * deg}}) {
    const Projection& p = c.projection;
    const glm::dvec3 forward(0, 0, -1), right(1, 0, 0), up(0, 1, 0);
    const glm::dvec3 d =
        p.kind == gpu::CAMERA_EQUIRECTANGULAR
            // theta from up, phi about up from forward
            ? std::sin(c.theta) * std::sin(c.phi) * right + std::cos(c.theta) * up +
                  std::sin(c.theta) * std::cos(c.phi) * forward
            : std::cos(c.theta) * forward +
                  std::sin(c.theta) * (std::cos(c.phi) * right + std::sin(c.phi) * up);
    Scene scene = emitterScene(glm::vec3(10.0 * d), 1.0f, glm::vec3(0.0f), 1.0);
    scene.camera.projection = p.kind;
    scene.camera.fisheyeFovRadians = float(p.fov);
    RenderOptions ro;
    ro.width = p.width;
    ro.height = p.height;
    GpuRender g = renderGpu(ctx(), scene, ro, 64, 64);
    ASSERT_FALSE(g.image.pixels.empty());
    glm::dvec3 sum(0.0);
    for (uint32_t y = 0; y < p.height; ++y) {
      for (uint32_t x = 0; x < p.width; ++x) {
        const double v = g.image.pixels[size_t(y) * p.width + x].x;
        if (v > 0.0) sum += v * p.solidAngle(x + 0.5, y + 0.5) * p.direction(x + 0.5, y + 0.5);
      }
    }
    const double pixelAngle = std::sqrt(p.solidAngle(p.width / 2.0, p.height / 2.0));
    const double angle = std::acos(std::min(1.0, glm::dot(glm::normalize(sum), d)));
    std::printf("[analytic] %-32s seen %.2e rad from its direction (%.3f of a pixel's %.3f rad)\n",
                c.name, angle, angle / pixelAngle, pixelAngle);
    // Measured 0.005 to 0.010 of a pixel's angle (dome, fisheye, equirectangular); bound 0.05:
    // a fisheye field of view 1% off moves the 60 degree direction by ~0.17 of a pixel.
    EXPECT_GT(glm::length(sum), 0.0) << c.name;
    EXPECT_LT(angle, 0.05 * pixelAngle) << c.name;
  }
}

// The tent filter's footprint (docs/distribution.md: each sub-pixel coordinate warped to a tent of
// radius one pixel). A straight vertical edge of an emitter (radiance 1 for x > edge, black
// elsewhere) in front of a pinhole camera: a pixel whose centre lies e pixels left of the edge
// sees the fraction of its samples beyond it, P(t > e) for t of density 1 - |t| on [-1, 1]:
// (1 - e)^2 / 2 for 0 <= e <= 1 and 1 - (1 + e)^2 / 2 for -1 <= e < 0, so the edge spreads over
// three columns; the box filter's footprint, a ramp over one column, must fail the same check.
TEST_F(Analytic, TentFilterFootprintAcrossAnEdge) {
  const uint32_t w = 32, h = 4, spp = 256;
  const double tanHalf = 0.25, aspect = double(w) / h, depth = 2.0;
  const double edgePixel = 16.05;  // where the edge falls, in pixel units from the left
  const double edgeX = ((2.0 * edgePixel / w) - 1.0) * tanHalf * aspect * depth;
  Scene scene = emitterScene(glm::vec3(0.0f, 0.0f, -100.0f), 0.001f, glm::vec3(0.0f), tanHalf);
  scene.spheres.clear();
  oracle::addQuad(scene, glm::vec3(float(edgeX), -5.0f, float(-depth)), glm::vec3(10, 0, 0),
                  glm::vec3(0, 10, 0), 0);
  auto tent = [](double e) {
    if (e >= 1.0) return 0.0;
    if (e <= -1.0) return 1.0;
    return e >= 0.0 ? (1.0 - e) * (1.0 - e) / 2.0 : 1.0 - (1.0 + e) * (1.0 + e) / 2.0;
  };
  for (uint32_t filter : {gpu::FILTER_TENT, gpu::FILTER_BOX}) {
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    ro.pixelFilter = filter;
    GpuRender g = renderGpu(ctx(), scene, ro, spp, 64);
    ASSERT_FALSE(g.image.pixels.empty());
    double worst = 0.0;
    for (uint32_t y = 0; y < h; ++y) {
      for (uint32_t x = 0; x < w; ++x) {
        const double expected = tent(edgePixel - (x + 0.5));
        worst = std::max(worst, std::abs(g.image.pixels[size_t(y) * w + x].x - expected));
      }
    }
    const bool isTent = filter == gpu::FILTER_TENT;
    std::printf(
        "[analytic] %s filter across an edge: worst |pixel - tent footprint| %.2e at %u "
        "spp\n",
        isTent ? "tent" : "box", worst, spp);
    // Measured: tent 2.8e-3 (stratified samples, 256 per pixel), bound 0.01; the box filter's
    // ramp 0.104 off the tent's footprint, required above 0.05.
    if (isTent) {
      EXPECT_LT(worst, 0.01);
    } else {
      EXPECT_GT(worst, 0.05);
    }
  }
}

// A white furnace for the glossy lobe (docs/distribution.md, "Glossy reflection"): a black plane
// with a white mirror weight (reflection 1, roughness 0.3 and 0.6) under a background of radiance
// 1, seen straight down within 8 degrees of its normal. Every reflected direction the lobe can
// produce there lies above the surface (cos^g with g = 245 and 13.4: the probability of reaching
// 80 degrees from R is below 1e-10), so an energy-conserving lobe returns exactly 1 at every
// pixel, whatever the sample; a lobe weighted by a wrong pdf, or one that gains or loses energy,
// does not.
TEST_F(Analytic, GlossyLobeWhiteFurnace) {
  for (float roughness : {0.3f, 0.6f}) {
    Scene scene = emitterScene(glm::vec3(0.0f, 0.0f, -100.0f), 0.001f, glm::vec3(0.0f), 0.14);
    scene.spheres.clear();
    Material glossy = makeDiffuseMaterial(glm::vec3(0.0f), true);
    glossy.reflection = glm::vec3(1.0f);
    glossy.roughness = roughness;
    oracle::addQuad(scene, {-5.0f, 0.0f, -5.0f}, {0.0f, 0.0f, 10.0f}, {10.0f, 0.0f, 0.0f},
                    oracle::addMaterial(scene, glossy, "glossy"));
    scene.background = glm::vec3(1.0f);
    scene.camera.position = {0.0f, 3.0f, 0.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    RenderOptions ro;
    ro.width = 32;
    ro.height = 24;
    ro.maxDepth = 2;
    GpuRender g = renderGpu(ctx(), scene, ro, 16, 16);
    ASSERT_FALSE(g.image.pixels.empty());
    double worst = 0.0;
    for (const glm::vec3& p : g.image.pixels) {
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(p[c]) - 1.0));
    }
    std::printf(
        "[analytic] glossy white furnace, roughness %.1f: worst |pixel - 1| %.2e, %llu "
        "reflected rays\n",
        roughness, worst, (unsigned long long)g.rays.reflected);
    // Measured 0 at both roughnesses (32x24, 16 spp, every pixel on the plane); bound 1e-5, the
    // float rounding of a few products of 1.
    EXPECT_LT(worst, 1e-5) << roughness;
    EXPECT_EQ(g.rays.reflected, uint64_t(ro.width) * ro.height * 16) << roughness;
  }
}

}  // namespace
}  // namespace curtain::test
