#include "scene_validation.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/instancing.h"

namespace curtain {
namespace {

bool isFinite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool isFinite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

std::string join(const std::string& where, const std::string& what) { return where + ": " + what; }

Status checkFinite(glm::vec3 v, const std::string& what, const std::string& where) {
  if (isFinite(v)) return {};
  return Error{join(where, what + " is not finite " + formatVec(v))};
}

Status validateMaterial(const Material& m, const std::string& where) {
  CURTAIN_TRY(checkFinite(m.diffuse, "diffuse", where));
  CURTAIN_TRY(checkFinite(m.specular, "specular", where));
  CURTAIN_TRY(checkFinite(m.reflection, "reflection", where));
  CURTAIN_TRY(checkFinite(m.transmission, "transmission", where));
  CURTAIN_TRY(checkFinite(m.absorption, "absorption", where));
  CURTAIN_TRY(checkFinite(m.emission, "emission", where));
  if (!std::isfinite(m.phongExponent) || m.phongExponent < 0.0f) {
    std::ostringstream s;
    s << "phong exponent " << m.phongExponent << " is not a non-negative number";
    return Error{join(where, s.str())};
  }
  // Snell's law divides by the ior, so zero or negative values have no meaning.
  if (!std::isfinite(m.ior) || m.ior <= 0.0f) {
    std::ostringstream s;
    s << "ior " << m.ior << " is not positive";
    return Error{join(where, s.str())};
  }
  return {};
}

Status validateLight(const Light& l, const std::string& where) {
  CURTAIN_TRY(checkFinite(l.position, "position", where));
  CURTAIN_TRY(checkFinite(l.direction, "direction", where));
  CURTAIN_TRY(checkFinite(l.intensity, "intensity", where));
  return {};
}

Status checkMaterialIndex(uint32_t material, size_t materialCount, const std::string& where) {
  if (material < materialCount) return {};
  std::ostringstream s;
  s << "material " << material << " is out of range (" << materialCount << " materials)";
  return Error{join(where, s.str())};
}

}  // namespace

std::string formatVec(glm::vec3 v) {
  std::ostringstream s;
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

std::string sourceDisplayName(const std::string& source) {
  std::string name = std::filesystem::path(source).filename().string();
  return name.empty() ? source : name;
}

Status validateIndices(const std::vector<uint32_t>& indices, size_t vertexCount,
                       const std::string& where) {
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= vertexCount) {
      std::ostringstream s;
      s << "index " << indices[i] << " at position " << i << " is out of range (" << vertexCount
        << " vertices)";
      return Error{join(where, s.str())};
    }
  }
  return {};
}

Status validateVertices(const Mesh& mesh, const std::string& where) {
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!isFinite(mesh.positions[i])) {
      return Error{join(where, "position " + std::to_string(i) + " is not finite " +
                                   formatVec(mesh.positions[i]))};
    }
  }
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) {
    return Error{join(where, "has " + std::to_string(mesh.normals.size()) + " normals for " +
                                 std::to_string(mesh.positions.size()) + " positions")};
  }
  for (size_t i = 0; i < mesh.normals.size(); ++i) {
    if (!isFinite(mesh.normals[i])) {
      return Error{join(where, "normal " + std::to_string(i) + " is not finite " +
                                   formatVec(mesh.normals[i]))};
    }
  }
  if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size()) {
    return Error{join(where, "has " + std::to_string(mesh.uvs.size()) + " uvs for " +
                                 std::to_string(mesh.positions.size()) + " positions")};
  }
  return {};
}

Status validateMesh(const Mesh& mesh, size_t materialCount, const std::string& where) {
  CURTAIN_TRY(validateVertices(mesh, where));
  if (mesh.indices.size() % 3 != 0) {
    return Error{join(where, "index count " + std::to_string(mesh.indices.size()) +
                                 " is not a multiple of 3")};
  }
  CURTAIN_TRY(validateIndices(mesh.indices, mesh.positions.size(), where));
  return checkMaterialIndex(mesh.material, materialCount, where);
}

FlattenedSize estimateFlattenedSize(const Scene& scene, bool instancing) {
  bool normals = false, colors = false;
  for (const Mesh& m : scene.meshes) {
    normals = normals || !m.normals.empty();
    colors = colors || !m.colors.empty();
  }
  const uint64_t perTriangle = sizeof(gpu::Triangle) + (normals ? sizeof(gpu::TriangleNormals) : 0) +
                               (colors || !scene.textures.empty() ? sizeof(gpu::TriangleAttributes) : 0) +
                               kBvhBuildBytesPerTriangle;
  const std::vector<bool> instanced =
      instancing ? instancedMeshes(scene) : std::vector<bool>(scene.meshes.size(), false);
  std::vector<bool> stored(scene.meshes.size(), false);
  FlattenedSize size;
  for (const MeshInstance& inst : scene.instances) {
    if (inst.mesh >= scene.meshes.size()) continue;  // validateScene reports it
    const uint64_t n = scene.meshes[inst.mesh].indices.size() / 3;
    if (instanced[inst.mesh]) {
      size.instancedTriangles += n;
      size.bytes += kBytesPerInstance;
      if (stored[inst.mesh]) continue;
      stored[inst.mesh] = true;
    }
    size.triangles += n;
    size.bytes += n * (perTriangle + inst.motionKeys.size() * sizeof(gpu::TriangleMotion));
  }
  return size;
}

uint64_t hostMemoryLimitBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  uint64_t limit = pages > 0 && pageSize > 0 ? uint64_t(pages) * uint64_t(pageSize) : UINT64_MAX;
  if (const char* mb = std::getenv("CURTAIN_HOST_MEMORY_MB")) {
    const unsigned long long v = std::strtoull(mb, nullptr, 10);
    if (v > 0 && v < limit / (1024 * 1024)) limit = uint64_t(v) * 1024 * 1024;
  }
  return limit;
}

Status checkFlattenedSize(const Scene& scene, uint64_t limitBytes, bool instancing) {
  const FlattenedSize size = estimateFlattenedSize(scene, instancing);
  if (size.bytes <= limitBytes) return {};
  auto gb = [](uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.1f GB", double(bytes) / 1e9);
    return std::string(text);
  };
  const std::string what =
      size.instancedTriangles > 0
          ? std::to_string(scene.instances.size()) + " instances with instanced meshes stored once give "
          : "flattening " + std::to_string(scene.instances.size()) + " instances gives ";
  return makeError(sourceDisplayName(scene.source),
                   what + std::to_string(size.triangles) + " triangles, about " + gb(size.bytes) +
                       " in host memory, more than the " + gb(limitBytes) +
                       " there is (host memory limit)");
}

Status validateScene(const Scene& scene) {
  const std::string file = sourceDisplayName(scene.source);
  CURTAIN_TRY(checkFlattenedSize(scene, hostMemoryLimitBytes()));
  const size_t materialCount = scene.materials.size();
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    std::string name = i < scene.materialNames.size() ? " '" + scene.materialNames[i] + "'" : "";
    CURTAIN_TRY(validateMaterial(scene.materials[i], file + ": material " + std::to_string(i) + name));
  }
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    CURTAIN_TRY(validateMesh(scene.meshes[i], materialCount,
                             file + ": mesh " + std::to_string(i) + " '" + scene.meshes[i].name + "'"));
  }
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const std::string where = file + ": instance " + std::to_string(i);
    const MeshInstance& inst = scene.instances[i];
    if (inst.mesh >= scene.meshes.size()) {
      return Error{join(where, "mesh " + std::to_string(inst.mesh) + " is out of range (" +
                                   std::to_string(scene.meshes.size()) + " meshes)")};
    }
    if (!isFinite(inst.objectToWorld)) return Error{join(where, "transform is not finite")};
  }
  for (size_t i = 0; i < scene.spheres.size(); ++i) {
    const std::string where = file + ": sphere " + std::to_string(i);
    const SphereDesc& s = scene.spheres[i];
    CURTAIN_TRY(checkFinite(s.center, "centre", where));
    if (!std::isfinite(s.radius) || s.radius <= 0.0f) {
      std::ostringstream m;
      m << "radius " << s.radius << " is not positive";
      return Error{join(where, m.str())};
    }
    CURTAIN_TRY(checkMaterialIndex(s.material, materialCount, where));
  }
  for (size_t i = 0; i < scene.cones.size(); ++i) {
    const std::string where = file + ": cone " + std::to_string(i);
    const ConeDesc& c = scene.cones[i];
    CURTAIN_TRY(checkFinite(c.base, "base", where));
    CURTAIN_TRY(checkFinite(c.apex, "apex", where));
    // A cone needs a length and at least one non-degenerate end; radii may be zero (a tip).
    if (!std::isfinite(c.baseRadius) || !std::isfinite(c.apexRadius) || c.baseRadius < 0.0f ||
        c.apexRadius < 0.0f || (c.baseRadius == 0.0f && c.apexRadius == 0.0f)) {
      std::ostringstream m;
      m << "radii " << c.baseRadius << " and " << c.apexRadius
        << " must be non-negative and not both zero";
      return Error{join(where, m.str())};
    }
    if (c.base == c.apex) return Error{join(where, "base and apex coincide")};
    CURTAIN_TRY(checkMaterialIndex(c.material, materialCount, where));
  }
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    CURTAIN_TRY(validateLight(scene.lights[i], file + ": light " + std::to_string(i)));
  }
  return {};
}

}  // namespace curtain
