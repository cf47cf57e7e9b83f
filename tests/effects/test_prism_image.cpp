// The issue's prism measured in the image (docs/spectral.md, "One wavelength"): a 60-degree N-BK7
// prism in its principal section (the y-z plane, axis along x), a camera looking into its front
// face near minimum deviation, and a thin emitting slit far behind it (10^4 units) where 550 nm
// leaves the back face. Rendered at one wavelength, the slit appears as a band whose row says
// which camera direction the prism turns onto the slit; its deviation (the angle between that
// direction and the one from the exit point to the slit) is compared with Snell's law and N-BK7's
// published Sellmeier coefficients, traced here in double, independently of the kernel and of the
// project's glass table. GPU and oracle images are measured alike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "../gpu/gpu_fixture.h"
#include "core/import/json_scene.h"
#include "render_support.h"

namespace curtain::test {
namespace {

// Schott N-BK7: n^2 = 1 + sum B_i l^2 / (l^2 - C_i), l in micrometres (Schott data sheet).
double bk7Index(double nm) {
  const double l2 = (nm * 1e-3) * (nm * 1e-3);
  const double b[3] = {1.03961212, 0.231792344, 1.01046945};
  const double c[3] = {0.00600069867, 0.0200179144, 103.560653};
  double n2 = 1.0;
  for (int i = 0; i < 3; ++i) n2 += b[i] * l2 / (l2 - c[i]);
  return std::sqrt(n2);
}

// Vectors of the y-z plane as (y, z).
struct V2 {
  double y = 0, z = 0;
};
V2 operator+(V2 a, V2 b) { return {a.y + b.y, a.z + b.z}; }
V2 operator-(V2 a, V2 b) { return {a.y - b.y, a.z - b.z}; }
V2 operator*(double s, V2 a) { return {s * a.y, s * a.z}; }
double dot(V2 a, V2 b) { return a.y * b.y + a.z * b.z; }
double cross(V2 a, V2 b) { return a.y * b.z - a.z * b.y; }
V2 unit(V2 a) { return (1.0 / std::sqrt(dot(a, a))) * a; }
V2 rotated(V2 a, double r) {
  return {a.y * std::cos(r) - a.z * std::sin(r), a.y * std::sin(r) + a.z * std::cos(r)};
}
double signedAngle(V2 from, V2 to) { return std::atan2(cross(from, to), dot(from, to)); }

// The prism's section: apex up, base at y = -0.6, faces 60 degrees apart.
const V2 kApex{0.9, 0.0};
const V2 kFrontBase{-0.6, 1.5 * std::tan(M_PI / 6.0)};
const V2 kBackBase{-0.6, -1.5 * std::tan(M_PI / 6.0)};

// The point where the ray (o, d) meets the segment a-b, if it does.
std::optional<V2> meet(V2 o, V2 d, V2 a, V2 b) {
  const V2 e = b - a;
  const double den = cross(d, e);
  if (std::abs(den) < 1e-15) return std::nullopt;
  const double t = cross(a - o, e) / den, s = cross(a - o, d) / den;
  if (t <= 0.0 || s < 0.0 || s > 1.0) return std::nullopt;
  return o + t * d;
}

// Snell's law in vector form; n faces the incoming d; none at total internal reflection.
std::optional<V2> refract(V2 d, V2 n, double eta) {
  const double c = -dot(d, n), k = 1.0 - eta * eta * (1.0 - c * c);
  if (k < 0.0) return std::nullopt;
  return eta * d + (eta * c - std::sqrt(k)) * n;
}

// A ray through both faces: the exit point and the direction it leaves in.
struct Exit {
  V2 point, dir;
};
std::optional<Exit> throughPrism(V2 o, V2 d, double n) {
  std::optional<V2> in = meet(o, d, kApex, kFrontBase);
  if (!in) return std::nullopt;
  const V2 frontNormal = unit({kFrontBase.z - kApex.z, kApex.y - kFrontBase.y});  // outward
  std::optional<V2> inside = refract(d, frontNormal, 1.0 / n);
  if (!inside) return std::nullopt;
  std::optional<V2> out = meet(*in, *inside, kApex, kBackBase);
  if (!out) return std::nullopt;
  const V2 backNormal = unit({kApex.z - kBackBase.z, kBackBase.y - kApex.y});  // outward
  std::optional<V2> leaving = refract(*inside, -1.0 * backNormal, n);
  if (!leaving) return std::nullopt;
  return Exit{*out, *leaving};
}

struct PrismLayout {
  V2 camera, forward;  // the camera and its view direction, in the y-z plane
  V2 slit;             // the slit's centre
  V2 slitNormal;       // the direction from the prism to the slit (the slit faces back along it)
};

// The camera at 8 units before the front face's midpoint, looking at it at minimum deviation for
// 550 nm; the slit 10^4 units along the ray that leaves.
PrismLayout makeLayout() {
  const double n = bk7Index(550.0);
  const V2 entry = 0.5 * (kApex + kFrontBase);
  const V2 frontNormal = unit({kFrontBase.z - kApex.z, kApex.y - kFrontBase.y});
  const double incidence = std::asin(n * std::sin(M_PI / 6.0));
  // Of the two directions at that incidence, the one that runs parallel to the base inside.
  V2 best{};
  double flattest = 1e9;
  for (double sign : {-1.0, 1.0}) {
    const V2 d = rotated(-1.0 * frontNormal, sign * incidence);
    std::optional<V2> inside = refract(d, frontNormal, 1.0 / n);
    if (inside && std::abs(inside->y) < flattest) {
      flattest = std::abs(inside->y);
      best = d;
    }
  }
  PrismLayout s;
  s.forward = best;
  s.camera = entry - 8.0 * best;
  std::optional<Exit> e = throughPrism(s.camera, best, n);
  EXPECT_TRUE(e.has_value());
  s.slitNormal = e ? e->dir : V2{0, -1};
  s.slit = e ? e->point + 1e4 * e->dir : V2{};
  return s;
}

// The deviation of camera direction d at index n: the angle from d to the direction from its
// exit point to the slit's centre (the ray that reaches the slit has the two equal).
std::optional<double> deviation(const PrismLayout& s, V2 d, double n) {
  std::optional<Exit> e = throughPrism(s.camera, d, n);
  if (!e) return std::nullopt;
  return signedAngle(d, s.slit - e->point);
}

// Snell's answer: the camera direction whose exit ray points at the slit's centre (bisection on
// the angle from the view direction), and its deviation.
struct Predicted {
  double viewAngle = 0, deviation = 0;
};
std::optional<Predicted> predict(const PrismLayout& s, double n) {
  auto miss = [&](double a) -> std::optional<double> {
    const V2 d = rotated(s.forward, a);
    std::optional<Exit> e = throughPrism(s.camera, d, n);
    if (!e) return std::nullopt;
    return signedAngle(e->dir, s.slit - e->point);
  };
  double lo = -0.05, hi = 0.05;
  std::optional<double> mlo = miss(lo), mhi = miss(hi);
  if (!mlo || !mhi || (*mlo > 0) == (*mhi > 0)) return std::nullopt;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    std::optional<double> m = miss(mid);
    if (!m) return std::nullopt;
    if ((*m > 0) == (*mlo > 0)) {
      lo = mid;
      mlo = m;
    } else {
      hi = mid;
    }
  }
  const double a = 0.5 * (lo + hi);
  std::optional<double> dev = deviation(s, rotated(s.forward, a), n);
  if (!dev) return std::nullopt;
  return Predicted{a, *dev};
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

constexpr uint32_t kWidth = 33;    // odd: the middle column's centre lies in the principal section
constexpr uint32_t kHeight = 240;  // rows span 3 degrees: 2.2e-4 rad per row
constexpr double kFovDegrees = 3.0;
constexpr double kSlitHalfAngle = 7.5e-4;  // the slit's angular half-thickness seen from the prism

std::string sceneText(const PrismLayout& s) {
  // The camera's up vector is +y; the image's vertical is then the principal section.
  const V2 target = s.camera + s.forward;
  const V2 across = V2{-s.slitNormal.z, s.slitNormal.y};  // in-plane, perpendicular to the slit ray
  const double half = kSlitHalfAngle * 1e4, wide = 400.0;
  auto corner = [&](double x, double t) {
    const V2 p = s.slit + t * across;
    return "[" + num(x) + ", " + num(p.y) + ", " + num(p.z) + "]";
  };
  const double h = 1.5 * std::tan(M_PI / 6.0);
  return R"({
  "camera": { "position": [0, )" + num(s.camera.y) + ", " + num(s.camera.z) +
         R"(], "lookAt": [0, )" + num(target.y) + ", " + num(target.z) + R"(], "fov": )" +
         num(kFovDegrees) + R"( },
  "background": [0, 0, 0],
  "materials": {
    "bk7": { "kd": 0, "kr": 1, "kt": 1, "ior": 1.5168, "fresnel": true,
             "dispersion": { "glass": "BK7" } },
    "slit": { "kd": 0, "emission": [1, 1, 1] }
  },
  "lights": [],
  "meshes": [
    { "name": "prism", "material": "bk7",
      "positions": [[-2, -0.6, )" + num(h) + R"(], [-2, -0.6, )" + num(-h) + R"(], [-2, 0.9, 0],
                    [2, -0.6, )" + num(h) + R"(], [2, -0.6, )" + num(-h) + R"(], [2, 0.9, 0]],
      "indices": [0, 2, 1, 3, 4, 5, 0, 4, 3, 0, 1, 4, 1, 5, 4, 1, 2, 5, 2, 3, 5, 2, 0, 3] },
    { "name": "slit", "material": "slit",
      "positions": [)" + corner(-wide, -half) + ", " + corner(wide, -half) + ", " +
         corner(wide, half) + ", " + corner(-wide, half) + R"(],
      "indices": [0, 1, 2, 0, 2, 3] }
  ]
})";
}

// The band's row centroid in the middle column, within `window` rows of `aroundRow`: the signal
// is the pixel's mean radiance (grey: any channel).
struct Band {
  double row = 0, total = 0;
};
template <typename Image>
Band bandIn(const Image& image, double aroundRow, int window) {
  Band b;
  double weighted = 0;
  const int centre = int(std::lround(aroundRow));
  for (int y = std::max(0, centre - window); y <= std::min(int(kHeight) - 1, centre + window); ++y) {
    const double v = image.pixels[size_t(y) * kWidth + kWidth / 2].x;
    weighted += v * (y + 0.5);
    b.total += v;
  }
  b.row = b.total > 0 ? weighted / b.total : -1.0;
  return b;
}

// The in-plane angle from the view direction of continuous row v (pinhole, lib/camera.glsl).
double viewAngleOfRow(double v) {
  const double ndcY = 1.0 - 2.0 * v / kHeight;
  return std::atan(ndcY * std::tan(0.5 * kFovDegrees * M_PI / 180.0));
}
double rowOfViewAngle(double a) {
  return 0.5 * kHeight * (1.0 - std::tan(a) / std::tan(0.5 * kFovDegrees * M_PI / 180.0));
}

class PrismImage : public GpuTest {};

TEST_F(PrismImage, DeviationOfThreeWavelengthsAgainstSnell) {
  const PrismLayout setup = makeLayout();
  Result<Scene> scene = parseJsonScene(sceneText(setup), "prism_measurement.json", ".");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  RenderOptions ro;
  ro.width = kWidth;
  ro.height = kHeight;
  ro.maxDepth = 4;  // camera, front face, back face, slit
  const uint32_t spp = 256;
  double worst = 0;
  double deviationAt[3] = {0, 0, 0};
  int k = 0;
  for (double nm : {450.0, 550.0, 650.0}) {
    const double n = bk7Index(nm);
    std::optional<Predicted> p = predict(setup, n);
    ASSERT_TRUE(p.has_value()) << nm << " nm: no ray through the prism reaches the slit";
    const double predictedRow = rowOfViewAngle(p->viewAngle);
    ro.fixedWavelengthNm = float(nm);
    GpuRender gpu = renderGpu(ctx(), scene.value(), ro, spp, 32);
    ASSERT_FALSE(gpu.image.pixels.empty());
    saveImage("PrismImage", "prism_" + std::to_string(int(nm)) + "nm", gpu.image);
    oracle::TraceOptions to;
    to.maxDepth = ro.maxDepth;
    to.minContribution = ro.minContribution;
    to.fixedWavelengthNm = nm;
    Result<oracle::OracleImage> ref =
        oracle::renderImage(scene.value(), kWidth, kHeight, spp, gpu.tables, gpu::FILTER_BOX, to);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    // 20 rows either side: the band is 7 rows wide, and the window keeps out any faint ghost of
    // internal reflections (one wavelength per image: the others are 28 and 48 rows away).
    const Band g = bandIn(gpu.image, predictedRow, 20), o = bandIn(ref.value(), predictedRow, 20);
    ASSERT_GT(g.total, 0.0) << nm << " nm: no band in the GPU image near row " << predictedRow;
    ASSERT_GT(o.total, 0.0) << nm << " nm: no band in the oracle image near row " << predictedRow;
    for (const auto& [who, band] : {std::pair{"GPU", g}, std::pair{"oracle", o}}) {
      std::optional<double> measured =
          deviation(setup, rotated(setup.forward, viewAngleOfRow(band.row)), n);
      ASSERT_TRUE(measured.has_value());
      const double error = std::abs(*measured - p->deviation);
      std::printf("%3.0f nm, n %.6f: Snell deviation %.6f rad at row %.3f; %s band at row %.3f, "
                  "deviation %.6f rad, |difference| %.2g rad\n",
                  nm, n, p->deviation, predictedRow, who, band.row, *measured, error);
      worst = std::max(worst, error);
    }
    deviationAt[k++] = p->deviation;
  }
  std::printf("prism image: worst |measured - Snell| %.3g rad\n", worst);
  // Measured 4.4e-7 rad (GPU and oracle alike, 550 nm), bound 1e-4 (the issue's). A kernel that
  // ignored the wavelength would draw every band at 550 nm's row, 0.01 rad off at 450 and 650.
  EXPECT_LT(worst, 1e-4);
  // The measurement resolves the dispersion: 450 and 650 nm lie over 100 tolerances apart
  // (0.0166 rad), violet deviated most (the deviations are clockwise, hence negative).
  EXPECT_GT(std::abs(deviationAt[0] - deviationAt[2]), 100 * 1e-4);
  EXPECT_GT(std::abs(deviationAt[0]), std::abs(deviationAt[1]));
  EXPECT_GT(std::abs(deviationAt[1]), std::abs(deviationAt[2]));
}

// The same image at a wavelength the scene cannot be given: a clear error, no render.
TEST_F(PrismImage, FixedWavelengthNeedsASpectralSceneAndAVisibleWavelength) {
  const PrismLayout setup = makeLayout();
  Result<Scene> spectral = parseJsonScene(sceneText(setup), "prism_measurement.json", ".");
  ASSERT_TRUE(spectral.ok()) << spectral.error().message;
  RenderOptions ro;
  ro.width = 8;
  ro.height = 8;
  ro.fixedWavelengthNm = 200.0f;
  auto farUv = Renderer::create(ctx(), spectral.value(), ro);
  ASSERT_FALSE(farUv.ok());
  EXPECT_NE(farUv.error().message.find("must lie in [360, 830] nm"), std::string::npos)
      << farUv.error().message;
  Scene rgb = spectral.value();
  rgb.dispersion.clear();
  ro.fixedWavelengthNm = 550.0f;
  auto notSpectral = Renderer::create(ctx(), rgb, ro);
  ASSERT_FALSE(notSpectral.ok());
  EXPECT_NE(notSpectral.error().message.find("needs spectral transport"), std::string::npos)
      << notSpectral.error().message;
}

}  // namespace
}  // namespace curtain::test
