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

// An optional per-vertex attribute, which must have one element per position.
Status checkCount(size_t count, size_t positions, const char* name, const std::string& where) {
  if (count == positions) return {};
  return makeError(where, std::string(name) + " has " + std::to_string(count) +
                              " elements for " + std::to_string(positions) + " positions");
}

// COLOR_0 (spec §3.7.2.1): VEC3 or VEC4 of FLOAT or normalised UNSIGNED_BYTE / UNSIGNED_SHORT,
// linear RGB(A); VEC3 gets alpha 1.
Result<std::vector<glm::vec4>> readColors(const tinygltf::Model& model, int accessor,
                                          const std::string& file, const std::string& where) {
  if (accessor < 0 || size_t(accessor) >= model.accessors.size()) {
    return makeError(where, "COLOR_0 accessor " + std::to_string(accessor) + " is out of range (" +
                                std::to_string(model.accessors.size()) + " accessors)");
  }
  const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
  const bool floats = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool unorm = a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                      a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (!floats && !unorm) {
    return makeError(where, "COLOR_0 has component type " + std::to_string(a.componentType) +
                                (a.normalized ? "" : " (not normalized)") +
                                ", expected FLOAT or normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
  }
  const int n = a.type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
  Result<std::vector<float>> flat = readAccessorFloats(model, accessor, n, file);
  if (!flat) return flat.error();
  std::vector<glm::vec4> out(flat->size() / size_t(n), glm::vec4(1.0f));
  for (size_t i = 0; i < out.size(); ++i) {
    for (int c = 0; c < n; ++c) out[i][c] = flat.value()[i * size_t(n) + size_t(c)];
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
  if (int uvs = attribute(primitive, "TEXCOORD_1"); uvs >= 0) {
    Result<std::vector<float>> t = readAccessorFloats(model, uvs, 2, file);
    if (!t) return t.error();
    mesh.uvs1 = toVectors<glm::vec2>(t.value());
    CURTAIN_TRY(checkCount(mesh.uvs1.size(), mesh.positions.size(), "TEXCOORD_1", where));
  }
  if (int colors = attribute(primitive, "COLOR_0"); colors >= 0) {
    Result<std::vector<glm::vec4>> c = readColors(model, colors, file, where);
    if (!c) return c.error();
    mesh.colors = std::move(c.value());
    CURTAIN_TRY(checkCount(mesh.colors.size(), mesh.positions.size(), "COLOR_0", where));
  }
  if (int tangents = attribute(primitive, "TANGENT"); tangents >= 0) {
    Result<std::vector<float>> t = readAccessorFloats(model, tangents, 4, file);
    if (!t) return t.error();
    mesh.tangents = toVectors<glm::vec4>(t.value());
    CURTAIN_TRY(checkCount(mesh.tangents.size(), mesh.positions.size(), "TANGENT", where));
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
