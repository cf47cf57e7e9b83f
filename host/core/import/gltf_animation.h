// glTF 2.0 node animation (spec §3.11 "Animations") sampled over the camera's shutter for motion
// blur (docs/distribution.md, "Motion"). Scene time is glTF seconds. Every animation of the file
// plays at once from time 0; before a sampler's first key time it holds the first value, after
// its last the last. Channels that target "translation", "rotation" or "scale" are read, with
// LINEAR (rotation: slerp), STEP and CUBICSPLINE (Hermite, spec Appendix C) samplers; "weights"
// (morph targets) are ignored with one warning.
//
// Errors name the file, the animation, and the channel or sampler: "Cube.gltf: animation 0
// sampler 1: output accessor 4 has 5 elements for 3 key times (LINEAR needs 3)".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "../error.h"
#include "../motion.h"

namespace curtain {

class GltfAnimation {
 public:
  // Reads and checks every animation of `model`. Warnings (ignored channels) go to `warnings`.
  static Result<GltfAnimation> read(const tinygltf::Model& model, const std::string& file,
                                    std::vector<std::string>& warnings);

  // True when some channel targets node `node`.
  bool animates(int node) const;

  // The node's local TRS at time t: its own translation, rotation and scale with the animated
  // ones replaced by their value at t. Only for nodes without "matrix" (the spec forbids
  // animating those; read() rejects it).
  TrsTransform localAt(const tinygltf::Node& node, int nodeIndex, double t) const;

  // Segments K that sampling [open, close] needs: the rotation swept by any animated node
  // (segmentsForRotation), and at least one segment per key interval that meets the interval so
  // that translation and scale keys are followed; 0 when nothing animated changes in it.
  uint32_t segmentsFor(double open, double close) const;

 private:
  enum class Path { Translation, Rotation, Scale };
  enum class Interpolation { Linear, Step, CubicSpline };
  struct Channel {
    int node = -1;
    Path path = Path::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;   // strictly increasing, seconds
    std::vector<float> values;  // width per element: 3 or 4; CUBICSPLINE: (in, value, out) per key
  };
  // The channel's value at time t (width 3 or 4 floats).
  static glm::dvec4 sample(const Channel& c, double t);

  std::vector<Channel> channels_;
};

}  // namespace curtain
