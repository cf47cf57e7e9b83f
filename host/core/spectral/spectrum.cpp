#include "spectrum.h"

#include <algorithm>
#include <cmath>

#include "../../../shaders/shared/spectral_tables.h"

namespace curtain::spectral {
namespace {

constexpr double kPdfA = 0.0072;  // 1/nm
constexpr double kPdfCenter = 538.0;

double tanhAt(double lambda) { return std::tanh(kPdfA * (lambda - kPdfCenter)); }

// Node i and fraction f of lambda in the 5 nm tables.
void nodeOf(double lambda, int& i, double& f) {
  const int last = int(gpu::SPECTRAL_NODES) - 1;
  const double x =
      std::clamp((lambda - kLambdaMinNm) / double(gpu::SPECTRAL_LAMBDA_STEP), 0.0, double(last));
  i = std::min(int(x), last - 1);
  f = x - i;
}

glm::dvec3 lerp3(const float* table, double lambda) {
  int i;
  double f;
  nodeOf(lambda, i, f);
  glm::dvec3 a(table[3 * i], table[3 * i + 1], table[3 * i + 2]);
  glm::dvec3 b(table[3 * i + 3], table[3 * i + 4], table[3 * i + 5]);
  return a + (b - a) * f;
}

}  // namespace

double wavelengthPdf(double lambda) {
  if (lambda < kLambdaMinNm || lambda > kLambdaMaxNm) return 0.0;
  const double c = std::cosh(kPdfA * (lambda - kPdfCenter));
  return kPdfA / ((tanhAt(kLambdaMaxNm) - tanhAt(kLambdaMinNm)) * c * c);
}

double sampleWavelength(double u) {
  const double t0 = tanhAt(kLambdaMinNm), t1 = tanhAt(kLambdaMaxNm);
  const double l = kPdfCenter + std::atanh(t0 + (t1 - t0) * u) / kPdfA;
  return std::clamp(l, kLambdaMinNm, kLambdaMaxNm);
}

glm::dvec3 heroWavelengths(double u) {
  auto wrap = [](double x) { return x - std::floor(x); };
  return {sampleWavelength(u), sampleWavelength(wrap(u + 1.0 / 3.0)),
          sampleWavelength(wrap(u + 2.0 / 3.0))};
}

glm::dvec3 basisAt(double lambda) { return lerp3(gpu::SPECTRAL_BASIS, lambda); }
glm::dvec3 cmfAt(double lambda) { return lerp3(gpu::SPECTRAL_CMF, lambda); }

double illuminantAt(double lambda) {
  int i;
  double f;
  nodeOf(lambda, i, f);
  return gpu::SPECTRAL_ILLUMINANT[i] +
         (double(gpu::SPECTRAL_ILLUMINANT[i + 1]) - gpu::SPECTRAL_ILLUMINANT[i]) * f;
}

double liftReflectance(const glm::dvec3& rgb, double lambda) {
  return glm::dot(rgb, basisAt(lambda));
}

double liftEmission(const glm::dvec3& rgb, double lambda) {
  return liftReflectance(rgb, lambda) * illuminantAt(lambda);
}

glm::dvec3 xyzToRgb(const glm::dvec3& xyz) {
  const float* m = gpu::SPECTRAL_XYZ_TO_RGB;
  return {m[0] * xyz.x + m[1] * xyz.y + m[2] * xyz.z, m[3] * xyz.x + m[4] * xyz.y + m[5] * xyz.z,
          m[6] * xyz.x + m[7] * xyz.y + m[8] * xyz.z};
}

glm::dvec3 spectralSampleToRgb(const glm::dvec3& radiance, const glm::dvec3& lambdas) {
  glm::dvec3 xyz(0.0);
  for (int i = 0; i < 3; ++i) {
    const double p = wavelengthPdf(lambdas[i]);
    if (p > 0.0) xyz += cmfAt(lambdas[i]) * (radiance[i] / (3.0 * p));
  }
  return xyzToRgb(xyz);
}

glm::dvec3 reflectanceRoundTrip(const glm::dvec3& rgb) {
  glm::dvec3 xyz(0.0);
  const double h = gpu::SPECTRAL_LAMBDA_STEP;
  auto integrand = [&](double l) { return cmfAt(l) * liftEmission(rgb, l); };
  for (uint32_t j = 0; j + 1 < gpu::SPECTRAL_NODES; ++j) {
    const double a = kLambdaMinNm + h * j;
    xyz += (h / 6.0) * (integrand(a) + 4.0 * integrand(a + 0.5 * h) + integrand(a + h));
  }
  return xyzToRgb(xyz);
}

}  // namespace curtain::spectral
