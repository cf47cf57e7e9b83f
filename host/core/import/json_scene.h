// Curtain's own JSON scene format: classic Whitted scenes written by hand (materials with kd, ks,
// shininess, kr, kt, ior; point, spot and directional lights; spheres, cones, inline meshes) plus
// glTF files placed under transforms, and the distribution effects: rectangle, disk and sphere
// area lights, rough materials, a thin-lens and non-pinhole cameras, and moving objects
// ("velocity") under a shutter interval. The format is documented in scenes/FORMAT.md.
//
// Parsing is strict: unknown keys, wrong types and out-of-range values are errors naming the file
// and the JSON pointer, e.g. "scene.json: /spheres/2/radius: expected a positive number, got -1".
// Comments (// and /* */) are allowed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "../error.h"
#include "../scene.h"

namespace curtain {

// Reads and parses a file; relative glTF paths resolve against the file's folder. Scene::source
// is the path; messages use its file name. A missing file is "<path>: file not found".
// `time`: the camera's shutter collapsed at this instant before motion is sampled
// (scene_loader.h SceneLoadOptions).
Result<Scene> loadJsonScene(const std::filesystem::path& path,
                            std::optional<double> time = std::nullopt);

// Parses scene text. `nameForErrors` prefixes every message and becomes Scene::source; relative
// glTF paths resolve against `baseDir`.
Result<Scene> parseJsonScene(const std::string& text, const std::string& nameForErrors,
                             const std::filesystem::path& baseDir,
                             std::optional<double> time = std::nullopt);

}  // namespace curtain
