#include "gltf_primitive.h"

#include <numeric>

#include "gltf_accessor.h"
#include "scene_validation.h"

namespace curtain {
namespace {

// The accessor index of an attribute, or -1.
int attribute(const tinygltf::Primitive& p, const char* name) {
  auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

template <typename V>
std::vector<V> toVectors(const std::vector<float>& flat) {
  constexpr int n = V::length();
  std::vector<V> out(flat.size() / n);
  for (size_t i = 0; i < out.size(); ++i) {
    for (int c = 0; c < n; ++c) out[i][c] = flat[i * n + static_cast<size_t>(c)];
  }
  return out;
}

}  // namespace

bool isTriangleMode(int mode) {
  // tinygltf leaves `mode` at -1 when the file omits it; the spec default is TRIANGLES (4).
  return mode == -1 || mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

std::vector<uint32_t> triangulate(const std::vector<uint32_t>& v, int mode) {
  if (mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) return v;
  std::vector<uint32_t> out;
  if (v.size() < 3) return out;
  out.reserve(3 * (v.size() - 2));
  for (size_t i = 0; i + 2 < v.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
    } else {
      out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
    }
  }
  return out;
}

Result<Mesh> convertPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                              const std::string& file, const std::string& where) {
  Mesh mesh;
  const int positionAccessor = attribute(primitive, "POSITION");
  if (positionAccessor < 0) return makeError(where, "has no POSITION attribute");
  Result<std::vector<float>> positions = readAccessorFloats(model, positionAccessor, 3, file);
  if (!positions) return positions.error();
  mesh.positions = toVectors<glm::vec3>(positions.value());

  if (int normals = attribute(primitive, "NORMAL"); normals >= 0) {
    Result<std::vector<float>> n = readAccessorFloats(model, normals, 3, file);
    if (!n) return n.error();
    mesh.normals = toVectors<glm::vec3>(n.value());
  }
  if (int uvs = attribute(primitive, "TEXCOORD_0"); uvs >= 0) {
    Result<std::vector<float>> t = readAccessorFloats(model, uvs, 2, file);
    if (!t) return t.error();
    mesh.uvs = toVectors<glm::vec2>(t.value());
  }
  CURTAIN_TRY(validateVertices(mesh, where));

  std::vector<uint32_t> vertices;
  if (primitive.indices >= 0) {
    Result<std::vector<uint32_t>> indices = readAccessorIndices(model, primitive.indices, file);
    if (!indices) return indices.error();
    vertices = std::move(indices.value());
    CURTAIN_TRY(validateIndices(vertices, mesh.positions.size(), where));
  } else {
    // Non-indexed geometry: the vertices in order (spec §3.7.2.1).
    vertices.resize(mesh.positions.size());
    std::iota(vertices.begin(), vertices.end(), 0u);
  }
  if ((primitive.mode == -1 || primitive.mode == TINYGLTF_MODE_TRIANGLES) && vertices.size() % 3) {
    return makeError(where, "TRIANGLES primitive has " + std::to_string(vertices.size()) +
                                " vertices, not a multiple of 3");
  }
  mesh.indices = triangulate(vertices, primitive.mode);
  return mesh;
}

}  // namespace curtain
