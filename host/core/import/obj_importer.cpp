#include "obj_importer.h"

#include "obj_textures.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <exception>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace curtain {
namespace {

glm::vec3 toVec3(const tinyobj::real_t* v) { return glm::vec3(v[0], v[1], v[2]); }
float maxComponent(glm::vec3 v) { return std::max(v.x, std::max(v.y, v.z)); }

// MTL `illum` (Wavefront MTL specification) on Curtain's material model. Every model keeps the
// Lambertian Kd term; Ka is ignored (OBJ has no ambient light; Scene::ambient stays 0).
//   0, 1      diffuse only: no highlight (0 "colour on, ambient off" cannot be unlit here).
//   2, 10     + Phong highlight Ks, Ns.
//   3, 8      + mirror ray with constant weight kr = Ks (8's "ray trace off" means an environment
//             map only, which Curtain does not have).
//   5         + Fresnel mirror: Schlick with F0 = Ks (MATERIAL_SCHLICK_CONDUCTOR).
//   4, 9      glass: reflection Ks and refraction, exact dielectric Fresnel.
//   7         refraction with Fresnel: as 4.
//   6         refraction, "Fresnel off": constant weights Ks and the transmission.
// Refraction weight (4, 6, 7, 9): the transmission filter Tf when given, else 1 - d when d < 1,
// else 1 (the model itself says light passes). Ni is the ior (1 when absent or not positive).
// Any other model with d < 1: dissolve is see-through without refraction, so the transmission is
// 1 - d with MATERIAL_THIN_WALLED. Illum outside 0..10 is read as 2, with a warning.
Material convertMaterial(const tinyobj::material_t& mtl, std::vector<std::string>& warnings,
                         const std::string& file) {
  Material m = makeDiffuseMaterial(toVec3(mtl.diffuse), true);
  m.phongExponent = std::max(mtl.shininess, 0.0f);
  m.ior = mtl.ior > 0.0f ? mtl.ior : 1.0f;
  m.emission = glm::max(toVec3(mtl.emission), glm::vec3(0.0f));
  const glm::vec3 ks = toVec3(mtl.specular);
  const float dissolve = std::clamp(mtl.dissolve, 0.0f, 1.0f);
  int illum = mtl.illum;
  if (illum < 0 || illum > 10) {
    warnings.push_back(file + ": material '" + mtl.name + "': illum " + std::to_string(illum) +
                       " is not a Wavefront model, read as 2");
    illum = 2;
  }
  const bool refracts = illum == 4 || illum == 6 || illum == 7 || illum == 9;
  if (illum >= 2) m.specular = ks;
  if (illum == 3 || illum == 8 || illum == 5 || refracts) m.reflection = ks;
  if (illum == 5) m.flags |= gpu::MATERIAL_SCHLICK_CONDUCTOR;
  if (refracts) {
    const glm::vec3 tf = toVec3(mtl.transmittance);
    m.transmission = maxComponent(tf) > 0.0f ? tf : glm::vec3(dissolve < 1.0f ? 1.0f - dissolve : 1.0f);
    if (illum != 6) m.flags |= gpu::MATERIAL_FRESNEL_DIELECTRIC;
  } else if (dissolve < 1.0f) {
    m.transmission = glm::vec3(1.0f - dissolve);
    m.flags |= gpu::MATERIAL_THIN_WALLED;
  }
  return m;
}

// Key of one OBJ corner: its position, normal and uv indices (-1 when absent).
struct CornerKey {
  int v, n, t;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  size_t operator()(const CornerKey& k) const {
    return std::hash<uint64_t>()((uint64_t(uint32_t(k.v)) << 32) ^ (uint64_t(uint32_t(k.n)) << 16) ^
                                 uint64_t(uint32_t(k.t)));
  }
};

// tinyobjloader resolves relative (negative) indices but only warns about those out of range and
// passes them on: every corner is checked here before it indexes the attribute arrays.
Status checkCornerIndices(const tinyobj::attrib_t& attrib, const tinyobj::shape_t& shape,
                          const std::string& file) {
  const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
  if (idx.size() < 3 * shape.mesh.material_ids.size()) {
    return makeError(file, "shape '" + shape.name + "': " +
                               std::to_string(shape.mesh.material_ids.size()) + " faces but " +
                               std::to_string(idx.size()) + " corners");
  }
  const size_t vertices = attrib.vertices.size() / 3, normals = attrib.normals.size() / 3,
               uvs = attrib.texcoords.size() / 2;
  auto bad = [&](size_t c, const char* what, int index, size_t count) {
    // OBJ numbers from 1 (tinyobjloader from 0, negative indices already counted back).
    return makeError(file, "shape '" + shape.name + "': face " + std::to_string(c / 3 + 1) +
                               ": " + what + " " + std::to_string(int64_t(index) + 1) +
                               " does not exist (the file has " + std::to_string(count) +
                               ", numbered from 1)");
  };
  for (size_t c = 0; c < idx.size(); ++c) {
    const tinyobj::index_t& i = idx[c];
    if (i.vertex_index < 0 || size_t(i.vertex_index) >= vertices) {
      return bad(c, "vertex", i.vertex_index, vertices);
    }
    // -1 means "none" for normals and uvs; anything else must exist.
    if (i.normal_index < -1 || (i.normal_index >= 0 && size_t(i.normal_index) >= normals)) {
      return bad(c, "normal", i.normal_index, normals);
    }
    if (i.texcoord_index < -1 || (i.texcoord_index >= 0 && size_t(i.texcoord_index) >= uvs)) {
      return bad(c, "texture coordinate", i.texcoord_index, uvs);
    }
  }
  return {};
}

// One Mesh from the faces of `shape` that use `material` (faces are triangles after loading).
// The shape's indices have passed checkCornerIndices.
Mesh buildMesh(const tinyobj::attrib_t& attrib, const tinyobj::shape_t& shape, int material,
               uint32_t sceneMaterial, std::vector<std::string>& warnings, const std::string& file) {
  Mesh mesh;
  const std::vector<int>& faceMaterials = shape.mesh.material_ids;
  const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
  size_t cornerCount = 0, withNormal = 0, withUv = 0;
  for (size_t f = 0; f < faceMaterials.size(); ++f) {
    if (faceMaterials[f] != material) continue;
    for (size_t c = 3 * f; c < 3 * f + 3; ++c) {
      ++cornerCount;
      withNormal += idx[c].normal_index >= 0;
      withUv += idx[c].texcoord_index >= 0;
    }
  }
  const bool allNormals = withNormal == cornerCount, allUvs = withUv == cornerCount;
  if (withNormal > 0 && !allNormals) {
    warnings.push_back(file + ": shape '" + shape.name + "': only some corners have normals; " +
                       "all are ignored (flat shading)");
  }
  std::unordered_map<CornerKey, uint32_t, CornerHash> corners;
  for (size_t f = 0; f < faceMaterials.size(); ++f) {
    if (faceMaterials[f] != material) continue;
    for (size_t c = 3 * f; c < 3 * f + 3; ++c) {
      CornerKey key{idx[c].vertex_index, allNormals ? idx[c].normal_index : -1,
                    allUvs ? idx[c].texcoord_index : -1};
      auto [it, inserted] = corners.try_emplace(key, static_cast<uint32_t>(mesh.positions.size()));
      if (inserted) {
        mesh.positions.push_back(toVec3(&attrib.vertices[3 * size_t(key.v)]));
        if (allNormals) mesh.normals.push_back(toVec3(&attrib.normals[3 * size_t(key.n)]));
        if (allUvs) {
          const tinyobj::real_t* t = &attrib.texcoords[2 * size_t(key.t)];
          mesh.uvs.push_back(glm::vec2(t[0], 1.0f - t[1]));
        }
      }
      mesh.indices.push_back(it->second);
    }
  }
  mesh.material = sceneMaterial;
  return mesh;
}

void addWarningLines(const std::string& text, const std::string& file, std::vector<std::string>& out) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) out.push_back(file + ": " + line);
  }
}

// The first mtllib of the OBJ, for messages (the OBJ's own name when it has none).
std::string mtlFileName(const std::filesystem::path& obj) {
  std::ifstream in(obj);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string keyword, name;
    if (words >> keyword >> name && keyword == "mtllib") return name;
  }
  return obj.filename().string();
}

}  // namespace

Result<Scene> loadObj(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(file, "file not found");
  if (!std::filesystem::is_regular_file(path, ec)) return makeError(file, "cannot open file");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = path.parent_path().string();
  tinyobj::ObjReader reader;
  bool parsed = false;
  try {
    parsed = reader.ParseFromFile(file, config);
  } catch (const std::exception& e) {  // tinyobjloader may throw (std::bad_alloc, std::length_error)
    return makeError(file, std::string("cannot parse the OBJ file: ") + e.what());
  }
  if (!parsed) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    return makeError(file, why.empty() ? "cannot read file" : why);
  }

  Scene scene;
  scene.source = file;
  addWarningLines(reader.Warning(), file, scene.warnings);
  const std::vector<tinyobj::material_t>& mtls = reader.GetMaterials();
  const std::string mtlName = mtlFileName(path);
  for (const tinyobj::material_t& mtl : mtls) {
    scene.materials.push_back(convertMaterial(mtl, scene.warnings, file));
    scene.materialNames.push_back(mtl.name);
    scene.materialTextures.push_back(
        readObjMaterialTextures(mtl, path.parent_path(), mtlName, scene));
  }
  uint32_t defaultMaterial = 0xFFFFFFFFu;  // for faces without (or with an unknown) usemtl

  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    CURTAIN_TRY(checkCornerIndices(reader.GetAttrib(), shape, file));
    std::vector<int> order;  // materials in order of first use, so meshes follow the file
    for (int m : shape.mesh.material_ids) {
      if (std::find(order.begin(), order.end(), m) == order.end()) order.push_back(m);
    }
    for (int m : order) {
      uint32_t sceneMaterial;
      if (m >= 0 && size_t(m) < mtls.size()) {
        sceneMaterial = uint32_t(m);
      } else {
        if (defaultMaterial == 0xFFFFFFFFu) {
          defaultMaterial = uint32_t(scene.materials.size());
          scene.materials.push_back(makeDiffuseMaterial(glm::vec3(0.8f), true));
          scene.materialNames.push_back("obj default");
          scene.materialTextures.emplace_back();
        }
        sceneMaterial = defaultMaterial;
      }
      Mesh mesh = buildMesh(reader.GetAttrib(), shape, m, sceneMaterial, scene.warnings, file);
      mesh.name = m >= 0 && size_t(m) < mtls.size() ? shape.name + "/" + mtls[size_t(m)].name : shape.name;
      scene.instances.push_back(MeshInstance{uint32_t(scene.meshes.size()), glm::mat4(1.0f)});
      scene.meshes.push_back(std::move(mesh));
    }
  }

  frameSceneBounds(scene);
  return scene;
}

}  // namespace curtain
