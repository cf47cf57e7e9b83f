// glTF 2.0 (.gltf with external or data: buffers, and binary .glb) into a Scene.
//
// What is read: the node hierarchy of the default scene (or scene 0), with matrix or TRS
// transforms; every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; POINTS and LINES
// are skipped with a warning), indexed or not, sparse accessors applied; POSITION, NORMAL,
// TEXCOORD_0; metallic-roughness materials and KHR_materials_transmission, _ior, _volume,
// _specular, _emissive_strength (gltf_material.h); KHR_lights_punctual; EXT_mesh_gpu_instancing;
// the first perspective camera; node animations (gltf_animation.h), sampled over the shutter of
// the scene's camera into motion keys (docs/distribution.md, "Motion"; with no shutter, the pose
// at its open time). Textures (gltf_textures.h): images decoded to RGBA8, samplers, the texture
// slots of every material with KHR_texture_transform into Scene::textures and
// Scene::materialTextures (kept parallel to Scene::materials), and TEXCOORD_1, COLOR_0 and
// TANGENT into the meshes.
//
// Geometry stays in object space: one Mesh per glTF primitive, shared by every node that uses its
// mesh, and one MeshInstance per use carrying the node's world transform (so normals are in object
// space and become world space through the inverse transpose downstream, which also covers
// negative-determinant transforms).
//
// Errors name the file and the place: "Box.gltf: mesh 'Cube' (0) primitive 0: index 7 at position
// 12 is out of range (8 vertices)"; a missing file is "<path>: file not found".
#pragma once

#include <filesystem>
#include <optional>

#include <glm/glm.hpp>

#include "../error.h"
#include "../scene.h"

namespace curtain {

// A whole scene from one glTF file. The camera is the first perspective camera met in the
// node hierarchy (hasCamera = true); without one the camera frames the scene bounds
// (frameSceneBounds) and hasCamera stays false. Background and ambient are black: glTF has none.
// Unsupported extensions: required -> error "X.gltf: extension E is required but not supported";
// only used -> one warning each in Scene::warnings, "X.gltf: ignoring extension E".
// `time`: sample the animations at this one instant (scene_loader.h SceneLoadOptions) rather
// than over the shutter.
Result<Scene> loadGltf(const std::filesystem::path& path, std::optional<double> time = std::nullopt);

// Adds the file's meshes, instances (under `transform` * node transform), materials and lights to
// `scene`; its cameras are ignored (the including scene has its own, whose shutter the animations
// are sampled over: set scene.camera first). Warnings go to
// scene.warnings. Used by the Curtain JSON format's "gltf" entries. On error `scene` may hold a
// partial import and should be discarded.
Status appendGltf(Scene& scene, const std::filesystem::path& path, const glm::mat4& transform);

}  // namespace curtain
