// The "environment" object of the Curtain JSON scene format (scenes/FORMAT.md,
// docs/environment.md): light from outside the scene, the same as the command line's --env,
// --env-intensity and --env-rotation.
#pragma once

#include <filesystem>

#include "../error.h"
#include "../scene.h"
#include "json_fields.h"

namespace curtain {

// {"kind": "constant", "radiance": colour (default 1), "intensity": K >= 0 (default 1)}: radiance
// times K in every direction.
// {"kind": "map", "file": ".hdr or .exr, relative to baseDir", "intensity": K >= 0 (default 1),
// "rotation": degrees about +Y (default 0)}: the map times K, turned (shared/environment.h).
// "kind" is required; a key the kind does not take is an error naming it, as is a map that
// cannot be loaded ("<file>: /environment/file: <the loader's message>").
Result<EnvironmentDesc> parseJsonEnvironment(const JsonNode& node,
                                             const std::filesystem::path& baseDir);

}  // namespace curtain
