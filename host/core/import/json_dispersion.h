// A material's "dispersion" in the Curtain JSON scene format (scenes/FORMAT.md, docs/spectral.md):
// exactly one of
//   {"glass": "BK7" | "SF11" | "fused-silica" | "diamond"}
//   {"sellmeier": {"B": [B1, B2, B3], "C": [C1, C2, C3]}}   (C_i in um^2, >= 0)
//   {"cauchy": [A, B]} or {"cauchy": [A, B, C]}             (n = A + B/l^2 + C/l^4, l in um)
//   {"abbe": V_d}                                            (V_d > 0, with the material's "ior"
//                                                             as n_d; KHR_materials_dispersion)
// The IOR it gives must be finite and at least 1 from 360 to 830 nm. Errors name the file and the
// field: "<file>: /materials/glass/dispersion/glass: unknown glass 'X' (valid: BK7, ...)".
#pragma once

#include "../../../shaders/shared/dispersion.h"
#include "../error.h"
#include "json_fields.h"

namespace curtain {

Result<gpu::MaterialDispersion> parseJsonDispersion(const JsonNode& node, float ior);

}  // namespace curtain
