// Participating media in the Scene (docs/media.md): the global medium and the interiors of
// materials, as the shared records of shaders/shared/media.h, and their GPU buffer.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../../../shaders/shared/media.h"

namespace curtain {

// What the scene's media are. A record whose sigmaA and sigmaS are 0 is no medium.
struct SceneMedia {
  // Around everything outside closed objects, inside the ball (center, radius) when radius > 0,
  // else everywhere. World coordinates.
  gpu::Medium global{};
  // Empty, or parallel to Scene::materials (materials past its end have no interior medium):
  // the scattering (sigmaS, phase, g) inside the material's closed objects. Its absorption is
  // the material's own Material::absorption, so sigmaA here is 0 and not read.
  std::vector<gpu::Medium> interior;
};

// sigmaA or sigmaS above 0 in some channel.
bool isMedium(const gpu::Medium& m);
// The scene needs the media kernel: a global medium, or an interior that scatters (an interior
// that only absorbs is Beer-Lambert absorption, FEATURE_ABSORPTION, as before).
bool usesMedia(const SceneMedia& media);

// The BINDING_MEDIA buffer: Medium[1 + materialCount] (shared/media.h), the global medium's
// centre moved to worldOrigin-relative coordinates (as the geometry, render/gpu_scene.h); empty
// when !usesMedia (the renderer binds its placeholder).
std::vector<gpu::Medium> makeMediaGpuData(const SceneMedia& media, size_t materialCount,
                                          const glm::dvec3& worldOrigin);

// Rayleigh's law (Strutt 1871): sigmaS(lambda) = sigmaSRef (lambdaRef / lambda)^4, wavelengths in
// the same unit (nm). For spectral transport; the RGB kernel takes per-channel coefficients.
double rayleighSigmaS(double sigmaSRef, double lambdaRefNm, double lambdaNm);
// Per-channel coefficients from one reference value by that law at RAYLEIGH_LAMBDA_R/G/B.
glm::vec3 rayleighSigmaSRgb(float sigmaSRef, float lambdaRefNm);

}  // namespace curtain
