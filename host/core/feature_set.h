// What a scene uses (design.md §1): computed from the Scene alone. It decides which kernel
// variant, buffers and sample tables a render needs; `curtain info` prints it.
#pragma once

#include <string>
#include <vector>

#include "scene.h"

namespace curtain {

struct FeatureSet {
  bool triangles = false;
  bool shadingNormals = false;
  bool spheres = false;
  bool cones = false;
  bool reflection = false;    // some material has a non-zero reflection weight
  bool refraction = false;    // some material transmits
  bool absorption = false;    // some transmitting material absorbs (Beer-Lambert)
  bool fresnel = false;       // dielectric Fresnel or Schlick weights
  bool thinWalled = false;
  bool emission = false;
  bool normalizedBrdf = false;
  bool classicBrdf = false;
  bool pointLights = false;
  bool spotLights = false;
  bool directionalLights = false;
  bool areaLights = false;
  bool depthOfField = false;
  bool motionBlur = false;
  uint32_t projection = gpu::CAMERA_PINHOLE;
  // The deepest ray tree that can change the image: 1 when nothing reflects or refracts.
  uint32_t maxUsefulDepth = 1;

  std::vector<std::string> used() const;    // names of the features present
  std::vector<std::string> absent() const;  // names of those left out
};

FeatureSet analyzeScene(const Scene& scene, uint32_t requestedMaxDepth);

}  // namespace curtain
