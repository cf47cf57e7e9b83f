#include "media.h"

#include <algorithm>

namespace curtain {

bool isMedium(const gpu::Medium& m) {
  return glm::any(glm::greaterThan(m.sigmaA, glm::vec3(0.0f))) ||
         glm::any(glm::greaterThan(m.sigmaS, glm::vec3(0.0f)));
}

bool usesMedia(const SceneMedia& media) {
  if (isMedium(media.global)) return true;
  return std::any_of(media.interior.begin(), media.interior.end(), [](const gpu::Medium& m) {
    return glm::any(glm::greaterThan(m.sigmaS, glm::vec3(0.0f)));
  });
}

std::vector<gpu::Medium> makeMediaGpuData(const SceneMedia& media, size_t materialCount,
                                          const glm::dvec3& worldOrigin) {
  if (!usesMedia(media)) return {};
  std::vector<gpu::Medium> out(1 + materialCount, gpu::Medium{});
  out[gpu::MEDIUM_GLOBAL] = media.global;
  out[gpu::MEDIUM_GLOBAL].center = glm::vec3(glm::dvec3(media.global.center) - worldOrigin);
  for (size_t k = 0; k < materialCount && k < media.interior.size(); ++k) {
    gpu::Medium m = media.interior[k];
    m.sigmaA = glm::vec3(0.0f);  // the material's absorption (shared/media.h)
    m.center = glm::vec3(0.0f);
    m.radius = 0.0f;
    out[1 + k] = m;
  }
  return out;
}

double rayleighSigmaS(double sigmaSRef, double lambdaRefNm, double lambdaNm) {
  const double r = lambdaRefNm / lambdaNm;
  return sigmaSRef * (r * r) * (r * r);
}

glm::vec3 rayleighSigmaSRgb(float sigmaSRef, float lambdaRefNm) {
  return glm::vec3(float(rayleighSigmaS(sigmaSRef, lambdaRefNm, gpu::RAYLEIGH_LAMBDA_R)),
                   float(rayleighSigmaS(sigmaSRef, lambdaRefNm, gpu::RAYLEIGH_LAMBDA_G)),
                   float(rayleighSigmaS(sigmaSRef, lambdaRefNm, gpu::RAYLEIGH_LAMBDA_B)));
}

}  // namespace curtain
