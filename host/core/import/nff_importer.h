// NFF (Eric Haines' Neutral File Format, as written by the Standard Procedural Databases 3.14) to
// Scene. The format and its quirks: ../shared/scenes/spd/NFF-FORMAT.md.
//
// Contract, per keyword (everything the SPD writes is kept; nothing is guessed from the file type
// downstream, so NFF's classic conventions are explicit flags here):
//  v  camera: from -> position, at -> target, up -> up (re-orthogonalised by the camera model),
//     resolution -> settings.width/height, angle -> verticalFovRadians (nffVerticalFovRadians).
//     hither is validated but not stored: the Whitted contract has no near plane, and no SPD scene
//     has geometry that close to the eye. No `v`: frameSceneBounds.
//  b  background radiance (default black).
//  l  point light, colour optional (default white), flags 0: NFF lights do not fall off.
//     NFF leaves the intensity to the renderer; SPD's Readme.txt suggests sqrt(N)/(2N) for each of
//     the N lights and for the ambient term, so light intensity = colour * sqrt(N)/(2N) and
//     Scene::ambient = sqrt(N)/(2N) (both computed once all lights are read).
//  f  classic Whitted material, flags 0 (no normalisation, no Fresnel), see nff_importer.cpp.
//  c  ConeDesc (analytic, open ends), one line or three: the numbers are a stream.
//  s  SphereDesc (analytic).
//  p  polygon, triangulated by ear clipping (gear faces are concave), winding kept.
//  pp polygon with a normal per vertex -> Mesh::normals.
// Consecutive polygons with the same material and the same kind (p or pp) share one Mesh with an
// identity instance; identical `f` lines share one Material.
//
// Errors name the file and line: "<file>:12: expected 3 numbers after 'from'". Non-finite numbers
// are rejected. Unusual but legal input (negative radii = inside-only) loads with a warning.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "../error.h"
#include "../scene.h"

namespace curtain {

// Reads and parses an NFF file; Scene::source is the path.
Result<Scene> loadNff(const std::filesystem::path& path);

// Parses NFF text; `name` prefixes every message (normally the file's path).
Result<Scene> parseNff(std::string_view text, const std::string& name);

// NFF.TXT defines `angle` as the angle between the centres of the top and bottom pixel rows (and
// of the leftmost and rightmost columns: NFF images are square). Curtain's camera spans the image
// edges, whose half-height is H / (H - 1) times that of the outer pixel centres, so
//   tan(verticalFov / 2) = tan(angle / 2) * H / (H - 1).
// For a non-square resolution the angle is taken to be the vertical one. (SPD's statistics put
// rays on the pixel corners, 513 x 513 for 512 x 512: rendering H + 1 rows with pixel centres on
// those corners needs tan(fov / 2) scaled by a further (H + 1) / H.)
float nffVerticalFovRadians(float angleDegrees, uint32_t height);

}  // namespace curtain
