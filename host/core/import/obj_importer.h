// Wavefront OBJ + MTL to Scene, through tinyobjloader (polygons fan-triangulated, winding kept).
//
// Contract:
//  - One Mesh (identity instance) per OBJ shape and material, vertices de-duplicated per
//    (position, normal, uv) triple. Normals are kept when every corner of the mesh has one; uvs
//    likewise, flipped to glTF's convention (v down) like every other Scene uv.
//  - Materials are energy-normalised (MATERIAL_NORMALIZED): MTL files such as the Cornell boxes
//    give albedos (Kd) and radiance (Ke) for physically based renderers, so the classic unnormalised
//    Whitted terms would be pi times too bright. The illum mapping is in obj_importer.cpp.
//  - OBJ has no lights: an emissive mesh (Ke > 0) only keeps its emission here. loadScene
//    (scene_loader.h) then makes each of its triangles an area light (appendEmissiveTriangleLights),
//    emitting Ke from the side its winding faces, so loadObj alone returns no lights.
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
