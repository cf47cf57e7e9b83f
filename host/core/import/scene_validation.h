// Checks that a Scene (or one mesh on its way into one) is safe to hand downstream: the BVH builder,
// the GPU upload and the oracle assume finite coordinates and in-range indices and do not check
// them again. Every importer calls validateScene on what it produces, so a bad file is a Result
// error naming the file and the place, never a crash or a NaN image.
//
// `where` arguments are message prefixes naming the file and the place, e.g.
// "Box.gltf: mesh 'Cube' (0) primitive 0"; the problem is appended after ": ".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "../error.h"
#include "../scene.h"

namespace curtain {

// Every index < vertexCount. Message: "<where>: index 7 at position 12 is out of range (8 vertices)".
Status validateIndices(const std::vector<uint32_t>& indices, size_t vertexCount,
                       const std::string& where);

// Finite positions and normals; normals empty or one per position; uvs likewise.
// Message: "<where>: position 3 is not finite (nan, 0, 1)".
Status validateVertices(const Mesh& mesh, const std::string& where);

// validateVertices, validateIndices, an index count that is a multiple of 3, and
// mesh.material < materialCount.
Status validateMesh(const Mesh& mesh, size_t materialCount, const std::string& where);

// The whole scene: checkFlattenedSize against hostMemoryLimitBytes(), then every mesh (named "mesh <i> '<name>'"), instance (mesh index, finite
// transform), sphere (finite centre, positive finite radius, material), cone, material (finite
// weights, positive ior) and light (finite position, direction, intensity). Messages start with
// the file name of scene.source, e.g. "scene.json: sphere 2: radius -1 is not positive".
Status validateScene(const Scene& scene);

// What the renderer's flattening (gpu_geometry.h) and its BVH builds would hold in host memory:
// per triangle its gpu::Triangle (48 bytes), the normals (48) when any mesh has them, the
// attributes (144) when the scene has textures or colours, 36 per motion key, and
// kBvhBuildBytesPerTriangle of BVH build state. With `instancing` (the renderer's default,
// core/instancing.h) an instanced mesh's triangles count once, plus kBytesPerInstance per
// instance; without it every instance is flattened (--flatten-instances).
struct FlattenedSize {
  uint64_t triangles = 0;  // triangles stored (instanced meshes once)
  uint64_t bytes = 0;
  uint64_t instancedTriangles = 0;  // triangles the instances place, with instancing
};
// BuildPrim (40 bytes, held twice while a node is split), BVH nodes (32 bytes per 2 leaves) and
// references (4): rounded up.
inline constexpr uint64_t kBvhBuildBytesPerTriangle = 128;
// PlacedInstance (136) on the host, gpu::Instance (112) for upload, and its top-level build state.
inline constexpr uint64_t kBytesPerInstance = 136 + 112 + kBvhBuildBytesPerTriangle;
FlattenedSize estimateFlattenedSize(const Scene& scene, bool instancing = true);

// The host memory a scene may use: the machine's physical memory, or CURTAIN_HOST_MEMORY_MB
// (mebibytes) when that is set to a smaller positive number (tests and the fuzz targets set it).
uint64_t hostMemoryLimitBytes();

// "<file>: flattening 10000 instances gives 800000000 triangles, about 170.2 GB in host memory,
// more than the 135.1 GB there is (host memory limit)": refused before anything is allocated.
// With instancing the message counts the triangles stored ("10000 instances of 1 instanced
// mesh(es) give ...").
Status checkFlattenedSize(const Scene& scene, uint64_t limitBytes, bool instancing = true);

// The file-name part of scene.source used as the prefix of validation messages.
std::string sourceDisplayName(const std::string& source);

// "(x, y, z)" with the stream's default precision, for messages.
std::string formatVec(glm::vec3 v);

}  // namespace curtain
