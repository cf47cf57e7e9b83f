// The media of the Curtain JSON scene format (scenes/FORMAT.md "medium", docs/media.md): the
// scene-level "medium" (fog, an atmosphere) and a material's "medium" (its interior's scattering).
#pragma once

#include "../../../shaders/shared/media.h"
#include "../error.h"
#include "json_fields.h"

namespace curtain {

// {"absorption": colour (default 0), "scattering": colour (default 0), "phase": "isotropic" |
//  "rayleigh" | "henyey-greenstein" | "mie" (default "isotropic"), "g": number in (-1, 1) (only
//  with "henyey-greenstein" and "mie", default 0), "ball": {"center": [x, y, z], "radius": r > 0}
//  (optional: the medium is inside that ball only)}. Colours are per unit length and >= 0.
// Errors name the file and the field: "<file>: /medium/g: expected a number in (-1, 1), got 1".
Result<gpu::Medium> parseJsonGlobalMedium(const JsonNode& node);

// A material's "medium": {"scattering", "phase", "g"} as above (no "absorption": the material's
// own "absorption" is its interior's, no "ball": the object's surface bounds it).
Result<gpu::Medium> parseJsonInteriorMedium(const JsonNode& node);

}  // namespace curtain
