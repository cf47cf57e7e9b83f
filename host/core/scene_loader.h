// Loads a scene file by its extension: .gltf/.glb (glTF 2.0), .json (Curtain), .nff (NFF), .obj.
// A camera whose up is zero or parallel to its view direction is an error (core/camera_basis.h).
#pragma once

#include <filesystem>
#include <optional>

#include "error.h"
#include "scene.h"

namespace curtain {

// What a command line changes in a scene while it loads.
struct SceneLoadOptions {
  // One instant of the animation and motion timeline, in scene seconds (docs/scale_out.md,
  // "Frames"): the camera's shutter is collapsed there before glTF animations and JSON motion are
  // sampled, so every object takes its pose at that time and nothing is blurred.
  std::optional<double> time;
};

Result<Scene> loadScene(const std::filesystem::path& path, const SceneLoadOptions& options = {});

}  // namespace curtain
