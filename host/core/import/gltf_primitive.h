// One glTF mesh primitive as a Curtain Mesh in object space (glTF 2.0 spec §3.7.2 "Meshes").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "../error.h"
#include "../scene.h"

namespace curtain {

// True for the modes that make triangles: TRIANGLES (also the default when `mode` is absent),
// TRIANGLE_STRIP and TRIANGLE_FAN. POINTS and LINE* primitives have no surface to hit.
bool isTriangleMode(int mode);

// A triangle list from the vertex order of `mode` (spec §3.7.2.1 "Topology Types"):
// strips p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}} (every other triangle reversed so that all
// keep one winding), fans p_i = {v_{i+1}, v_{i+2}, v_0}.
std::vector<uint32_t> triangulate(const std::vector<uint32_t>& vertices, int mode);

// POSITION, NORMAL, TEXCOORD_0, TEXCOORD_1, COLOR_0 (VEC3 or VEC4 of FLOAT or normalised
// UNSIGNED_BYTE / UNSIGNED_SHORT; VEC3 gets alpha 1) and TANGENT of the primitive and its triangle
// list; each optional attribute must have one element per position. Indices are checked
// against the vertex count before triangulation, so a message names the position in the glTF
// index accessor: "<where>: index 7 at position 12 is out of range (8 vertices)". `where` is like
// "Box.gltf: mesh 'Cube' (0) primitive 0"; `file` prefixes accessor errors.
// The material index is left 0 for the caller.
Result<Mesh> convertPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                              const std::string& file, const std::string& where);

}  // namespace curtain
