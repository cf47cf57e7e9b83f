// Loads a scene file by its extension: .gltf/.glb (glTF 2.0), .json (Curtain), .nff (NFF), .obj.
// A camera whose up is zero or parallel to its view direction is an error (core/camera_basis.h).
#pragma once

#include <filesystem>

#include "error.h"
#include "scene.h"

namespace curtain {

Result<Scene> loadScene(const std::filesystem::path& path);

}  // namespace curtain
