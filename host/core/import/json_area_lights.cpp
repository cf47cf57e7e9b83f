#include "json_area_lights.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace curtain {
namespace {

constexpr float kTwoPi = 6.28318530717959f;

// Duff et al. 2017, as docs/distribution.md's basis(n): the disk's fan is laid out in the same
// tangent frame the kernel samples the disk in.
void basis(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
  const float s = n.z >= 0.0f ? 1.0f : -1.0f;
  const float a = -1.0f / (s + n.z);
  const float c = n.x * n.y * a;
  t = glm::vec3(1.0f + s * n.x * n.x * a, s * c, -s * n.x);
  b = glm::vec3(c, s + n.y * n.y * a, -n.y);
}

Result<JsonLight> parseRectangle(const JsonNode& node, JsonLight out) {
  Light& l = out.light;
  CURTAIN_TRY(readRequiredKey(node, "position", l.position, readVec3));
  CURTAIN_TRY(readRequiredKey(node, "edgeU", l.edgeU, readVec3));
  CURTAIN_TRY(readRequiredKey(node, "edgeV", l.edgeV, readVec3));
  const glm::vec3 n = glm::cross(l.edgeU, l.edgeV);
  // The emitting side and the area both come from the cross product; zero leaves neither.
  if (!(glm::length(n) > 0.0f)) {
    return node.error("edgeU and edgeV are parallel (or zero): the rectangle has no area");
  }
  l.direction = glm::normalize(n);
  return out;
}

Result<JsonLight> parseDisk(const JsonNode& node, JsonLight out) {
  Light& l = out.light;
  CURTAIN_TRY(readRequiredKey(node, "position", l.position, readVec3));
  CURTAIN_TRY(readRequiredKey(node, "direction", l.direction, readDirection));
  CURTAIN_TRY(readRequiredKey(node, "radius", l.radius, readPositive));
  return out;
}

Result<JsonLight> parseSphere(const JsonNode& node, JsonLight out) {
  CURTAIN_TRY(readRequiredKey(node, "position", out.light.position, readVec3));
  CURTAIN_TRY(readRequiredKey(node, "radius", out.light.radius, readPositive));
  return out;
}

// A material that reflects nothing and emits `emission`: the surface adds the light's radiance
// where it is seen (its lighting of the scene is the light's own, sampled by area).
uint32_t addBlackMaterial(Scene& scene, glm::vec3 emission, const std::string& name) {
  Material m = makeDiffuseMaterial(glm::vec3(0.0f), true);
  m.emission = emission;
  scene.materials.push_back(m);
  scene.materialNames.push_back(name);
  return static_cast<uint32_t>(scene.materials.size() - 1);
}

void addSurfaceMesh(Scene& scene, Mesh mesh, const std::string& name, uint32_t material) {
  mesh.name = name;
  mesh.material = material;
  mesh.lightSurface = true;
  scene.instances.push_back(MeshInstance{static_cast<uint32_t>(scene.meshes.size()), glm::mat4(1.0f)});
  scene.meshes.push_back(std::move(mesh));
}

// The emitting face moved back by `offset` along -normal, a little larger, with its winding
// reversed: the black back of a one-sided lamp. The kernel adds a material's emission on whichever
// side a ray hits, so without it a rectangle or disk seen from behind would glow although it emits
// nothing that way. The margin hides the front face's rim, which a back of the same size would
// leave uncovered at oblique views (and so bright a rim saturates even as a sliver of a pixel).
Mesh backFace(Mesh face, glm::vec3 centre, glm::vec3 normal, float offset) {
  for (glm::vec3& p : face.positions) p = centre + (p - centre) * (1.0f + kLightBackMargin) - offset * normal;
  for (size_t i = 0; i + 2 < face.indices.size(); i += 3) std::swap(face.indices[i + 1], face.indices[i + 2]);
  return face;
}

Mesh rectangleMesh(const Light& l) {
  Mesh mesh;
  const glm::vec3 u = 0.5f * l.edgeU, v = 0.5f * l.edgeV;
  // cross(p1 - p0, p2 - p0) = cross(edgeU, edgeU + edgeV) = cross(edgeU, edgeV): the emitting side.
  mesh.positions = {l.position - u - v, l.position + u - v, l.position + u + v, l.position - u + v};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

Mesh diskMesh(const Light& l) {
  Mesh mesh;
  glm::vec3 t, b;
  basis(l.direction, t, b);
  mesh.positions.push_back(l.position);
  for (uint32_t i = 0; i < kDiskLightSegments; ++i) {
    const float phi = kTwoPi * static_cast<float>(i) / static_cast<float>(kDiskLightSegments);
    mesh.positions.push_back(l.position + l.radius * (std::cos(phi) * t + std::sin(phi) * b));
  }
  for (uint32_t i = 0; i < kDiskLightSegments; ++i) {
    const uint32_t a = 1 + i, c = 1 + (i + 1) % kDiskLightSegments;
    // cross(t, b) = n for this basis, so counter-clockwise in (t, b) faces the emitting side.
    mesh.indices.insert(mesh.indices.end(), {0u, a, c});
  }
  return mesh;
}

}  // namespace

bool isAreaLightType(const std::string& type) {
  return type == "rectangle" || type == "disk" || type == "sphere";
}

Result<JsonLight> parseJsonAreaLight(const JsonNode& node, const std::string& type) {
  // Unknown keys first, so that a misspelt key is reported before any value it might explain.
  if (type == "rectangle") {
    CURTAIN_TRY(checkKeys(node, {"type", "position", "edgeU", "edgeV", "radiance", "visible"}));
  } else if (type == "disk") {
    CURTAIN_TRY(checkKeys(node, {"type", "position", "direction", "radius", "radiance", "visible"}));
  } else {
    CURTAIN_TRY(checkKeys(node, {"type", "position", "radius", "radiance", "visible"}));
  }
  JsonLight out;
  out.light.intensity = glm::vec3(1.0f);
  out.light.flags = 0;  // radiance: the area-measure estimate has its own 1/d^2
  CURTAIN_TRY(readOptionalKey(node, "radiance", out.light.intensity, readColor));
  CURTAIN_TRY(readOptionalKey(node, "visible", out.visible, readBool));
  if (type == "rectangle") {
    out.light.type = gpu::LIGHT_RECTANGLE;
    return parseRectangle(node, out);
  }
  if (type == "disk") {
    out.light.type = gpu::LIGHT_DISK;
    return parseDisk(node, out);
  }
  out.light.type = gpu::LIGHT_SPHERE;
  return parseSphere(node, out);
}

void appendLightSurface(Scene& scene, const Light& light, const std::string& name) {
  const uint32_t material = addBlackMaterial(scene, light.intensity, name);
  if (light.type == gpu::LIGHT_SPHERE) {
    SphereDesc s;
    s.center = light.position;
    s.radius = light.radius;
    s.material = material;
    scene.spheres.push_back(s);
    return;
  }
  const bool rectangle = light.type == gpu::LIGHT_RECTANGLE;
  Mesh face = rectangle ? rectangleMesh(light) : diskMesh(light);
  const float size = rectangle ? std::max(glm::length(light.edgeU), glm::length(light.edgeV))
                               : 2.0f * light.radius;
  Mesh back = backFace(face, light.position, light.direction, kLightBackOffset * size);
  addSurfaceMesh(scene, std::move(face), name, material);
  addSurfaceMesh(scene, std::move(back), name + " back", addBlackMaterial(scene, glm::vec3(0.0f), name + " back"));
}

}  // namespace curtain
