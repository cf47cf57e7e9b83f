// Loads a scene file by its extension: .gltf/.glb (glTF 2.0), .json (Curtain), .nff (NFF), .obj.
#pragma once

#include <filesystem>

#include "error.h"
#include "scene.h"

namespace curtain {

Result<Scene> loadScene(const std::filesystem::path& path);

}  // namespace curtain
