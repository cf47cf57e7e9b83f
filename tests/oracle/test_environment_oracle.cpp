// oracle/environment.h: the direction convention of shaders/shared/environment.h at known
// directions, and the sampling distribution's statistics: the pdf integrates to 1 over the sphere,
// a chi-square fit of the sampler against the pdf, sample(u) and pdf(d) agree, and importance
// sampling of an irradiance integral agrees with uniform sampling of the same map. Each
// statistical check has a negative control (a deliberately wrong density) that must fail it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "oracle/environment.h"

namespace curtain::oracle {
namespace {

using glm::dvec2;
using glm::dvec3;
constexpr double kPi = std::numbers::pi;

// A strongly non-uniform 16 x 8 map (as in tests/core): a gradient, a sun 1e4 times brighter, a
// black row, black texels beside bright ones.
EnvironmentMap sunMap() {
  EnvironmentMap m{16, 8, std::vector<glm::vec3>(16 * 8)};
  for (uint32_t y = 0; y < 8; ++y) {
    for (uint32_t x = 0; x < 16; ++x) {
      m.texels[y * 16 + x] = glm::vec3(0.1f + 0.05f * x, 0.2f + 0.1f * y, 0.3f);
    }
  }
  m.texels[2 * 16 + 5] = glm::vec3(3e3f, 2.5e3f, 2e3f);
  for (uint32_t x = 0; x < 16; ++x) m.texels[6 * 16 + x] = glm::vec3(0.0f);
  m.texels[3 * 16 + 0] = m.texels[3 * 16 + 9] = glm::vec3(0.0f);
  return m;
}

// A smooth sky: brighter towards +Y and towards u = 0.3, 64 x 32.
EnvironmentMap skyMap() {
  EnvironmentMap m{64, 32, std::vector<glm::vec3>(64 * 32)};
  for (uint32_t y = 0; y < 32; ++y) {
    for (uint32_t x = 0; x < 64; ++x) {
      double u = (x + 0.5) / 64, v = (y + 0.5) / 32;
      double blob = 20.0 * std::exp(-(std::pow(u - 0.3, 2) + std::pow(v - 0.3, 2)) / 0.005);
      m.texels[y * 64 + x] = glm::vec3(0.5 + blob, 0.7 * (1 - v) + blob, 1.0 - 0.5 * v);
    }
  }
  return m;
}

double luminance(const dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(EnvironmentOracle, UvOfTheSixAxes) {
  struct Axis {
    dvec3 d;
    dvec2 uv;
  } axes[] = {{{0, 0, -1}, {0.0, 0.5}},  {{1, 0, 0}, {0.25, 0.5}}, {{0, 0, 1}, {0.5, 0.5}},
              {{-1, 0, 0}, {0.75, 0.5}}, {{0, 1, 0}, {0.0, 0.0}},  {{0, -1, 0}, {0.0, 1.0}}};
  for (const Axis& a : axes) {
    dvec2 uv = environmentUv(a.d, 0.0);
    EXPECT_NEAR(uv.x, a.uv.x, 1e-15) << a.d.x << " " << a.d.y << " " << a.d.z;
    EXPECT_NEAR(uv.y, a.uv.y, 1e-15) << a.d.x << " " << a.d.y << " " << a.d.z;
    dvec3 back = environmentDirection(a.uv, 0.0);
    EXPECT_NEAR(glm::length(back - a.d), 0.0, 1e-15);
  }
  // Rotation by +90 degrees (counter-clockwise seen from above): the map's -Z (u = 0) appears
  // towards world -X, and world -Z shows the map's +X (u = 0.25).
  EXPECT_NEAR(glm::length(environmentDirection({0.0, 0.5}, kPi / 2) - dvec3(-1, 0, 0)), 0, 1e-15);
  EXPECT_NEAR(environmentUv({0, 0, -1}, kPi / 2).x, 0.25, 1e-15);
  EXPECT_NEAR(environmentUv({-1, 0, 0}, kPi / 2).x, 0.0, 1e-15);
}

TEST(EnvironmentOracle, BilinearRadianceAtTheAxes) {
  // 4 x 2 map, red = {1, 2, 4, 8} by column plus 100 in row 1, green = 1, blue = row.
  EnvironmentMap m{4, 2, std::vector<glm::vec3>(8)};
  for (uint32_t y = 0; y < 2; ++y) {
    for (uint32_t x = 0; x < 4; ++x) m.texels[y * 4 + x] = glm::vec3((1 << x) + 100 * y, 1, y);
  }
  Environment e = Environment::fromMap(m, dvec3(1.0, 2.0, 1.0), 0.0);
  // At v = 0.5 rows 0 and 1 mix half and half; u = 0 mixes columns 3 and 0 (the wrap).
  auto red = [&](dvec3 d) { return e.radiance(d).r; };
  EXPECT_DOUBLE_EQ(red({0, 0, -1}), 0.5 * (4.5 + 104.5));  // u = 0: columns 3, 0
  EXPECT_DOUBLE_EQ(red({1, 0, 0}), 0.5 * (1.5 + 101.5));   // u = 0.25: columns 0, 1
  EXPECT_DOUBLE_EQ(red({0, 0, 1}), 0.5 * (3.0 + 103.0));   // u = 0.5: columns 1, 2
  EXPECT_DOUBLE_EQ(red({-1, 0, 0}), 0.5 * (6.0 + 106.0));  // u = 0.75: columns 2, 3
  EXPECT_DOUBLE_EQ(red({0, 1, 0}), 4.5);                   // top: row 0 only, u = 0 at the pole
  EXPECT_DOUBLE_EQ(red({0, -1, 0}), 104.5);                // bottom: row 1 only
  EXPECT_EQ(e.radiance({0, 1, 0}), dvec3(4.5, 2.0, 0.0));  // green scaled by 2
  // Texel centres give the texel itself, times the scale.
  for (uint32_t y = 0; y < 2; ++y) {
    for (uint32_t x = 0; x < 4; ++x) {
      dvec3 d = environmentDirection({(x + 0.5) / 4, (y + 0.5) / 2}, 0.0);
      dvec3 want = dvec3(1, 2, 1) * dvec3(m.texels[y * 4 + x]);
      EXPECT_NEAR(glm::length(e.radiance(d) - want), 0.0, 1e-12) << x << " " << y;
    }
  }
  // Turned by +90 degrees, world -X shows what the unturned map shows at -Z.
  Environment turned = Environment::fromMap(m, dvec3(1.0, 2.0, 1.0), kPi / 2);
  EXPECT_NEAR(turned.radiance({-1, 0, 0}).r, red({0, 0, -1}), 1e-12);
  EXPECT_NEAR(turned.radiance({0, 0, -1}).r, red({1, 0, 0}), 1e-12);
}

TEST(EnvironmentOracle, UvRoundTripAndUnitDirections) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    dvec2 uv(U(rng), U(rng) * 0.998 + 0.001);  // away from the poles, where u is undefined
    double rot = 4.0 * U(rng) - 2.0;
    dvec3 d = environmentDirection(uv, rot);
    EXPECT_NEAR(glm::length(d), 1.0, 1e-15);
    dvec2 back = environmentUv(d, rot);
    double du = std::abs(back.x - uv.x);
    du = std::min(du, 1.0 - du);  // u wraps
    worst = std::max({worst, du, std::abs(back.y - uv.y)});
  }
  std::printf("[environment] uv round trip: worst %.2e (bound 1e-12)\n", worst);
  EXPECT_LE(worst, 1e-12);  // measured 9.7e-15 (acos near v = 0.001), bound 1e-12
}

// Integrates f over the sphere by the midpoint rule in (theta, phi) with dw = sin(theta):
// n x 2n cells, deliberately not aligned with the map's texels (the map is rotated by 0.7).
template <typename F>
double sphereIntegral(int n, F f) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    double theta = kPi * (i + 0.5) / n;
    for (int j = 0; j < 2 * n; ++j) {
      double phi = kPi * (j + 0.5) / n;
      dvec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      sum += f(d) * std::sin(theta);
    }
  }
  return sum * (kPi / n) * (kPi / n);
}

TEST(EnvironmentOracle, PdfIntegratesToOne) {
  Environment sun = Environment::fromMap(sunMap(), dvec3(1.0), 0.7);
  Environment sky = Environment::fromMap(skyMap(), dvec3(1.0), 0.7);
  Environment white = Environment::constant(dvec3(1.0));
  double a = sphereIntegral(1000, [&](dvec3 d) { return sun.pdf(d); });
  double b = sphereIntegral(1000, [&](dvec3 d) { return sky.pdf(d); });
  const int n = 200;
  double c = sphereIntegral(n, [&](dvec3 d) { return white.pdf(d); });
  // The midpoint rule gives int sin(theta) = 2 (h / 2) / sin(h / 2) exactly, h = pi / n.
  const double midpoint = (kPi / (2 * n)) / std::sin(kPi / (2 * n));
  std::printf("[environment] integral of pdf: sun map 1 %+.2e, sky map 1 %+.2e, constant "
              "(midpoint rule) 1 %+.2e\n", a - 1.0, b - 1.0, c / midpoint - 1.0);
  // The midpoint rule is off only in cells that straddle a texel edge (the density jumps there):
  // measured |1 - integral| 1.8e-12 (sun), 1.1e-4 (sky), bound 1e-3.
  EXPECT_NEAR(a, 1.0, 1e-3);
  EXPECT_NEAR(b, 1.0, 1e-3);
  EXPECT_NEAR(c / midpoint, 1.0, 1e-12);  // constant: only rounding
}

TEST(EnvironmentOracle, SampleAndPdfAgree) {
  for (double rot : {0.0, 0.7, -2.5}) {
    Environment e = Environment::fromMap(sunMap(), dvec3(1.0, 0.5, 2.0), rot);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    double worstPdf = 0.0, worstL = 0.0;
    int boundary = 0;
    for (int i = 0; i < 200000; ++i) {
      EnvironmentSample s = e.sample({U(rng), U(rng)});
      ASSERT_NEAR(glm::length(s.direction), 1.0, 1e-14);
      ASSERT_GT(s.pdf, 0.0);
      double p = e.pdf(s.direction);
      double rel = std::abs(p - s.pdf) / s.pdf;
      if (rel > 1e-9) {
        // Only a sample on a texel edge may land in the neighbouring texel after the round trip.
        dvec2 uv = environmentUv(s.direction, rot);
        double eu = std::abs(uv.x * 16 - std::round(uv.x * 16));
        double ev = std::abs(uv.y * 8 - std::round(uv.y * 8));
        EXPECT_LT(std::min(eu, ev), 1e-9) << "sample " << i;
        ++boundary;
        continue;
      }
      worstPdf = std::max(worstPdf, rel);
      dvec3 l = e.radiance(s.direction);
      worstL = std::max(worstL, glm::length(l - s.radiance) / std::max(glm::length(l), 1e-300));
    }
    std::printf("[environment] rotation %.1f: sample pdf vs pdf(d) worst rel %.2e, radiance %.2e, "
                "%d on texel edges\n", rot, worstPdf, worstL, boundary);
    EXPECT_LE(worstPdf, 1e-12);  // measured 6.6e-16, bound 1e-12
    EXPECT_EQ(worstL, 0.0);      // the very same function of the very same direction
    EXPECT_LE(boundary, 2);      // measured 0 of 200000
  }
}

TEST(EnvironmentOracle, EdgeInputsAreFinite) {
  Environment e = Environment::fromMap(sunMap(), dvec3(1.0), 0.3);
  for (dvec2 u : {dvec2(0, 0), dvec2(1, 1), dvec2(1, 0), dvec2(0, 1), dvec2(0.5, 1.0)}) {
    EnvironmentSample s = e.sample(u);
    EXPECT_TRUE(std::isfinite(s.pdf) && s.pdf >= 0.0) << u.x << " " << u.y;
    EXPECT_NEAR(glm::length(s.direction), 1.0, 1e-14);
    EXPECT_TRUE(std::isfinite(luminance(s.radiance)));
  }
  EXPECT_EQ(e.sample({0.3, 0.0}).pdf, 0.0);  // v = 0 is the pole: pdf 0, the sample is dropped
  EXPECT_EQ(e.sample({0.3, 1.0}).pdf, 0.0);
  EXPECT_EQ(e.pdf({0, 1, 0}), 0.0);
  EXPECT_EQ(e.pdf({0, -1, 0}), 0.0);
  EXPECT_TRUE(std::isfinite(luminance(e.radiance({0, 1, 0}))));
  Environment none;
  EXPECT_EQ(none.sample({0.5, 0.5}).pdf, 0.0);
  EXPECT_EQ(none.radiance({1, 0, 0}), dvec3(0.0));
}

// Upper 0.1% point of chi-square with k degrees of freedom, Wilson & Hilferty (1931) (within 0.1%
// of the tables for k > 30).
double chiSquareCritical999(int k) {
  const double z = 3.0902;  // standard normal 0.999 quantile
  double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

// Pearson's chi-square of observed against expected counts, bins with expected < 5 pooled into
// one (the usual rule, as in pbrt-v4's chi2 tests). Returns {chi2, degrees of freedom}.
std::pair<double, int> chiSquare(const std::vector<double>& observed,
                                 const std::vector<double>& expected) {
  double chi2 = 0.0, pooledO = 0.0, pooledE = 0.0;
  int bins = 0;
  for (size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] < 5.0) {
      pooledO += observed[i];
      pooledE += expected[i];
      continue;
    }
    chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
    ++bins;
  }
  if (pooledE >= 5.0) {
    chi2 += (pooledO - pooledE) * (pooledO - pooledE) / pooledE;
    ++bins;
  }
  return {chi2, bins - 1};
}

TEST(EnvironmentOracle, ChiSquareOfTheSamplerAgainstThePdf) {
  // Bins: 32 in world phi x 16 in cos(theta), equal solid angle, not aligned with the 16 x 8
  // texels (rotation 0.3). A bin is a rectangle in (phi, theta) and so in the map's (u, v); so is
  // its overlap with a texel, over which pdf * sin(theta) is constant: the expected count is
  // sum over overlaps of pdf(centre) * 2 pi^2 sin(theta_centre) * du * dv, exact.
  const double rot = 0.3;
  const uint32_t W = 16, H = 8, NP = 32, NZ = 16;
  const size_t N = 2000000;
  Environment e = Environment::fromMap(sunMap(), dvec3(1.0), rot);
  // Bin edges in the map's u (world u shifted by rot / 2 pi) and v.
  auto expectedCounts = [&](bool linearInZ) {
    std::vector<double> expected(NP * NZ, 0.0);
    for (uint32_t bz = 0; bz < NZ; ++bz) {
      double z0 = 1.0 - 2.0 * bz / NZ, z1 = 1.0 - 2.0 * (bz + 1) / NZ;
      double v0 = std::acos(z0) / kPi, v1 = std::acos(z1) / kPi;
      for (uint32_t bp = 0; bp < NP; ++bp) {
        double u0 = double(bp) / NP + rot / (2 * kPi), u1 = u0 + 1.0 / NP;
        for (uint32_t y = 0; y < H; ++y) {
          double a = std::max(v0, double(y) / H), b = std::min(v1, double(y + 1) / H);
          if (b <= a) continue;
          for (uint32_t x = 0; x < W; ++x) {
            for (int wrap = -1; wrap <= 1; ++wrap) {  // the bin's u range may cross u = 1
              double c = std::max(u0, double(x) / W + wrap);
              double d = std::min(u1, double(x + 1) / W + wrap);
              if (d <= c) continue;
              double vc = 0.5 * (a + b);
              dvec3 dir = environmentDirection({0.5 * (c + d) - wrap, vc}, rot);
              double mass;
              if (!linearInZ) {
                mass = e.pdf(dir) * 2 * kPi * kPi * std::sin(kPi * vc) * (d - c) * (b - a);
              } else {  // negative control: the texel's mass spread uniformly in cos(theta)
                double p = e.texelProbability(x, y) * (d - c) * W;
                double zt0 = std::cos(kPi * y / H), zt1 = std::cos(kPi * (y + 1) / H);
                mass = p * (std::cos(kPi * a) - std::cos(kPi * b)) / (zt0 - zt1);
              }
              expected[bz * NP + bp] += mass * N;
            }
          }
        }
      }
    }
    return expected;
  };
  std::vector<double> observed(NP * NZ, 0.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (size_t i = 0; i < N; ++i) {
    dvec3 d = e.sample({U(rng), U(rng)}).direction;
    double phi = std::atan2(d.x, -d.z) / (2 * kPi);
    if (phi < 0) phi += 1.0;
    uint32_t bp = std::min(uint32_t(phi * NP), NP - 1);
    uint32_t bz = std::min(uint32_t((1.0 - d.y) / 2.0 * NZ), NZ - 1);
    observed[bz * NP + bp] += 1.0;
  }
  std::vector<double> expected = expectedCounts(false);
  double total = 0.0;
  for (double x : expected) total += x;
  EXPECT_NEAR(total / N, 1.0, 1e-12);
  auto [chi2, dof] = chiSquare(observed, expected);
  auto [wrong, wrongDof] = chiSquare(observed, expectedCounts(true));
  std::printf("[environment] chi-square: %.1f with %d dof (0.1%% critical %.1f); negative control "
              "(mass uniform in cos theta per row) %.1f with %d dof\n",
              chi2, dof, chiSquareCritical999(dof), wrong, wrongDof);
  EXPECT_LT(chi2, chiSquareCritical999(dof));         // measured 439 of 615.5 (511 dof)
  EXPECT_GT(wrong, chiSquareCritical999(wrongDof));   // measured 9752
}

// The irradiance integral E(n) = int L(w) max(0, n . w) dw (luminance), estimated with N samples.
struct Estimate {
  double mean = 0.0, standardError = 0.0;
};
template <typename Draw>
Estimate estimate(size_t n, Draw draw) {
  double sum = 0.0, sum2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double f = draw();
    sum += f;
    sum2 += f * f;
  }
  double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1))};
}

TEST(EnvironmentOracle, ImportanceSamplingAgreesWithUniformSampling) {
  const size_t N = 1000000;
  struct Case {
    const char* name;
    EnvironmentMap map;
    double rot;
  } cases[] = {{"sky", skyMap(), 0.4}, {"sun", sunMap(), -1.1}};
  const dvec3 normals[] = {{0, 1, 0}, {0, -1, 0}, {1, 0, 0}, glm::normalize(dvec3(1, 1, 1)),
                           glm::normalize(dvec3(-0.3, 0.2, -1))};
  for (const Case& c : cases) {
    Environment e = Environment::fromMap(c.map, dvec3(1.0), c.rot);
    for (const dvec3& n : normals) {
      std::mt19937_64 rng(17);
      std::uniform_real_distribution<double> U(0.0, 1.0);
      Estimate is = estimate(N, [&] {
        EnvironmentSample s = e.sample({U(rng), U(rng)});
        return s.pdf > 0.0 ? luminance(s.radiance) * std::max(0.0, glm::dot(n, s.direction)) / s.pdf
                           : 0.0;
      });
      Estimate uniform = estimate(N, [&] {
        double z = 1.0 - 2.0 * U(rng), phi = 2 * kPi * U(rng), r = std::sqrt(1.0 - z * z);
        dvec3 w(r * std::cos(phi), z, r * std::sin(phi));
        return luminance(e.radiance(w)) * std::max(0.0, glm::dot(n, w)) * 4.0 * kPi;
      });
      // Negative control: the same samples weighted by the density in (u, v) without the
      // 1 / sin(theta) of the change to solid angle.
      Estimate broken = estimate(N, [&] {
        EnvironmentSample s = e.sample({U(rng), U(rng)});
        double sinTheta = std::sqrt(1.0 - s.direction.y * s.direction.y);
        return s.pdf > 0.0 ? luminance(s.radiance) * std::max(0.0, glm::dot(n, s.direction)) /
                                 (s.pdf * sinTheta)
                           : 0.0;
      });
      double sigma = std::hypot(is.standardError, uniform.standardError);
      double z = (is.mean - uniform.mean) / sigma;
      double zBroken = (broken.mean - uniform.mean) / std::hypot(broken.standardError,
                                                                 uniform.standardError);
      std::printf("[environment] %s n=(%.2f,%.2f,%.2f): importance %.5f +- %.5f, uniform %.5f +- "
                  "%.5f, z %.2f (bound 4); negative control z %.1f\n",
                  c.name, n.x, n.y, n.z, is.mean, is.standardError, uniform.mean,
                  uniform.standardError, z, zBroken);
      EXPECT_LT(std::abs(z), 4.0);        // measured |z| <= 2.04 over the 10 cases
      EXPECT_GT(std::abs(zBroken), 4.0);  // measured >= 20.7
      // Where the bright part faces n, light sampling must beat uniform sampling (measured, +Y:
      // sky 0.0030 vs 0.0136, sun 0.20 vs 1.19; with each texel weighted by its own luminance
      // instead of its cell's bilinear average the sun's was 3.0, worse than uniform). Facing
      // away, the samples go where the cosine is 0 and uniform sampling may win (sky -Y 0.0021
      // vs 0.0010): no check there.
      if (n.y > 0.9) {
        EXPECT_LT(is.standardError, 0.5 * uniform.standardError);
      }
    }
  }
}

TEST(EnvironmentOracle, ConstantEnvironmentIsUniformOverTheSphere) {
  Environment e = Environment::constant(dvec3(1.0, 0.5, 0.25));
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double sumY = 0.0;
  const int N = 400000;
  for (int i = 0; i < N; ++i) {
    EnvironmentSample s = e.sample({U(rng), U(rng)});
    EXPECT_NEAR(glm::length(s.direction), 1.0, 1e-14);
    EXPECT_EQ(s.pdf, 1.0 / (4 * kPi));
    EXPECT_EQ(s.radiance, dvec3(1.0, 0.5, 0.25));
    sumY += s.direction.y;
  }
  // The mean of y over the sphere is 0 with standard deviation 1 / sqrt(3 N).
  EXPECT_LT(std::abs(sumY / N), 4.0 / std::sqrt(3.0 * N));
  for (dvec2 u : {dvec2(0, 0), dvec2(1, 1), dvec2(0, 1)}) {
    EXPECT_NEAR(glm::length(e.sample(u).direction), 1.0, 1e-15);
  }
  EXPECT_EQ(e.radiance({0, 1, 0}), dvec3(1.0, 0.5, 0.25));
}

}  // namespace
}  // namespace curtain::oracle
