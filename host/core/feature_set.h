// What a scene uses (design.md §1): computed from the Scene alone. It selects the trace kernel's
// variant (a bit mask of shaders/shared/features.h, passed as a specialisation constant), which
// sample tables are made and the ray depth that can matter. `curtain info` and --stats print it.
#pragma once

#include <string>
#include <vector>

#include "../../shaders/shared/features.h"
#include "scene.h"

namespace curtain {

struct FeatureSet {
  uint32_t mask = 0;  // FEATURE_* bits
  // The deepest ray tree that can change the image: 1 when nothing reflects or refracts.
  uint32_t maxUsefulDepth = 1;

  bool has(uint32_t feature) const { return (mask & feature) != 0; }
  std::vector<std::string> used() const;    // names of the features present
  std::vector<std::string> absent() const;  // names of those left out
  // "specialised 0x1234 (triangles spheres ...)" or "full (all features)".
  std::string variantName() const;
};

// The name of one FEATURE_* bit ("spheres", "depth-of-field", ...).
const char* featureName(uint32_t feature);

FeatureSet analyzeScene(const Scene& scene, uint32_t requestedMaxDepth);

// The full variant: every code path compiled in (for comparison and the benchmark).
FeatureSet uberFeatureSet(uint32_t requestedMaxDepth);

}  // namespace curtain
