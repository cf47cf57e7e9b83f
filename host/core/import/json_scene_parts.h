// The self-contained objects of the Curtain JSON scene format (scenes/FORMAT.md): camera, render
// settings, material, light and transform. Each reads one JSON object, rejects unknown keys and
// names the JSON pointer of any bad value. The document level (references between objects,
// geometry, glTF includes) is json_scene.cpp.
#pragma once

#include <glm/glm.hpp>

#include "../error.h"
#include "../motion.h"
#include "../scene.h"
#include "json_area_lights.h"
#include "json_fields.h"

namespace curtain {

// "camera": position, lookAt, up, fov (vertical, degrees), aperture (lens radius), focusDistance,
// projection, fisheyeFov (degrees), shutter [open, close].
Result<Camera> parseJsonCamera(const JsonNode& node);

// "settings": width, height, spp, maxDepth, seed, minContribution; absent keys keep `defaults`.
Result<RenderSettings> parseJsonSettings(const JsonNode& node, const RenderSettings& defaults);

// One entry of "materials": kd, ks, shininess, kr, kt, ior, absorption, emission, roughness and
// the flags fresnel, conductor, normalized, thin. Absent weights are 0: classic Whitted.
Result<Material> parseJsonMaterial(const JsonNode& node);

// One entry of "lights", by its "type": point, spot, directional, or the area lights rectangle,
// disk and sphere (json_area_lights.h), which may also ask for their surface to be seen.
Result<JsonLight> parseJsonLight(const JsonNode& node);

// "transform": {"matrix": [16 numbers, column-major]} or {"translate", "rotate", "scale"},
// composed as T * R * S (glTF's order). "rotate" is {"axis": [3], "angle": degrees} or
// {"quaternion": [x, y, z, w]}.
Result<glm::mat4> parseJsonTransform(const JsonNode& node);

// The same without "matrix" (an error there: motion interpolates the parts), as its parts.
Result<TrsTransform> parseJsonTrs(const JsonNode& node);

}  // namespace curtain
