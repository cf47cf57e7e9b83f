// MTL texture maps (Wavefront MTL and its PBR extension as read by tinyobjloader) onto the
// texture slots of core/texture/texture.h:
//   map_Kd         baseColor (sRGB)
//   map_Ke         emissive (sRGB)
//   map_Ns         metallicRoughness, baked at load: G = the glTF roughness r whose Phong exponent
//                  phongExponentFromRoughness(r) is Ns * texel (texel = red byte / 255; inverted
//                  as alpha = sqrt(2 / (p + 2)), r = sqrt(alpha)), B = 0 (not metallic)
//   norm           normal (a tangent-space normal map, linear)
//   bump, map_bump normal, baked at load from the height map h (red byte / 255): the normal
//                  normalize((-bm dh/dx, -bm dh/dy, 1)) by central differences in texel units
//                  (wrapped), with bm the -bm option (default 1), stored as n / 2 + 1/2.
// Files are read with stb_image relative to the .obj's folder (RGBA8; as for glTF, grey becomes
// grey RGB and missing alpha 255); -clamp on gives CLAMP_TO_EDGE both ways, else REPEAT; -o and -s
// (u and v) become the slot's transform; norm's -bm is the normal scale; -colorspace linear reads
// map_Kd or map_Ke as linear. Warnings, each naming the .mtl, the material and the map: a map
// that cannot be read (the slot stays empty); an option that is not applied (-type, -t, -mm,
// -imfchan other than the default or r); map_Ke under a zero Ke; bump beside norm; and the maps
// not read at all (map_Ka, map_Ks, map_d, disp, refl, map_Pr, map_Pm, map_Ps). Classic materials
// sample the slots as docs/textures.md says.
#pragma once

#include <filesystem>
#include <string>

#include <tiny_obj_loader.h>

#include "../scene.h"

namespace curtain {

// The texture uses of one MTL material; textures it reads are appended to scene.textures.
// `mtlName` names the .mtl in messages.
MaterialTextures readObjMaterialTextures(const tinyobj::material_t& mtl,
                                         const std::filesystem::path& folder,
                                         const std::string& mtlName, Scene& scene);

}  // namespace curtain
