// Wavefront OBJ + MTL to Scene, through tinyobjloader (polygons fan-triangulated, winding kept).
//
// Contract:
//  - One Mesh (identity instance) per OBJ shape and material, vertices de-duplicated per
//    (position, normal, uv) triple. Normals are kept when every corner of the mesh has one; uvs
//    likewise, flipped to glTF's convention (v down) like every other Scene uv.
//  - Materials are energy-normalised (MATERIAL_NORMALIZED): MTL files such as the Cornell boxes
//    give albedos (Kd) and radiance (Ke) for physically based renderers, so the classic unnormalised
//    Whitted terms would be pi times too bright. The illum mapping is in obj_importer.cpp.
//  - OBJ has no lights: each emissive mesh (Ke > 0) keeps its emission and also gets a point light
//    (inverse-square) just off its area-weighted centroid on the side facing the scene's centre,
//    with intensity Ke * area, the on-axis intensity of a Lambertian emitter. An approximation
//    until area lights exist (issue 4); it is reported in Scene::warnings.
//  - OBJ has no camera: frameSceneBounds (from +Z looking -Z, which looks into the open side of
//    the Cornell boxes).
// Errors name the file: "<file>: cannot open file", or tinyobjloader's message.
#pragma once

#include <filesystem>

#include "../error.h"
#include "../scene.h"

namespace curtain {

Result<Scene> loadObj(const std::filesystem::path& path);

}  // namespace curtain
