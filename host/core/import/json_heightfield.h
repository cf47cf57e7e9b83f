// The "heightfields" entries of the Curtain JSON format (scenes/FORMAT.md "Height fields"): a
// height map from a file (16-bit PNG or PGM, host/core/heightfield/heightfield_files.h) or from a
// procedural generator (heightfield_generators.h), placed by origin and extent and scaled by
// heightScale. Strict like the rest of the format: unknown keys and bad values are errors naming
// the file and the JSON pointer.
#pragma once

#include <filesystem>
#include <functional>

#include "../error.h"
#include "../scene.h"
#include "json_fields.h"

namespace curtain {

// Resolves an object's "material" key to a Scene::materials index (the scene parser's lookup).
using JsonMaterialLookup = std::function<Result<uint32_t>(const JsonNode& owner)>;

// Reads one entry and appends it to scene.heightfields; relative "file" paths resolve against
// baseDir.
Status appendJsonHeightfield(Scene& scene, const JsonNode& node, const std::filesystem::path& baseDir,
                             const JsonMaterialLookup& material);

}  // namespace curtain
