#include "analytic_scenes.h"

namespace curtain::oracle {

uint32_t addMaterial(Scene& scene, const Material& material, const std::string& name) {
  scene.materials.push_back(material);
  scene.materialNames.push_back(name);
  return uint32_t(scene.materials.size() - 1);
}

uint32_t addQuad(Scene& scene, glm::vec3 corner, glm::vec3 edgeU, glm::vec3 edgeV,
                 uint32_t material) {
  Mesh mesh;
  mesh.name = "quad" + std::to_string(scene.meshes.size());
  mesh.positions = {corner, corner + edgeU, corner + edgeU + edgeV, corner + edgeV};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.material = material;
  scene.meshes.push_back(mesh);
  uint32_t index = uint32_t(scene.meshes.size() - 1);
  MeshInstance instance;
  instance.mesh = index;
  scene.instances.push_back(instance);
  return index;
}

namespace {

constexpr float kHalfWidth = 1000.0f;

Scene emptyScene(const std::string& name) {
  Scene scene;
  scene.source = "<built-in: " + name + ">";
  scene.hasCamera = true;
  return scene;
}

}  // namespace

Scene diffusePlaneScene(glm::vec3 albedo, bool normalized) {
  Scene scene = emptyScene("diffuse plane");
  uint32_t m = addMaterial(scene, makeDiffuseMaterial(albedo, normalized), "plane");
  float w = 2.0f * kHalfWidth;
  addQuad(scene, glm::vec3(-kHalfWidth, 0.0f, -kHalfWidth), glm::vec3(0.0f, 0.0f, w),
          glm::vec3(w, 0.0f, 0.0f), m);
  scene.camera.position = glm::vec3(0.0f, 5.0f, 0.0f);
  scene.camera.target = glm::vec3(0.0f);
  scene.camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
  return scene;
}

Scene facingMirrorsScene(glm::vec3 emission, glm::vec3 reflection, float gap) {
  Scene scene = emptyScene("facing mirrors");
  Material mirror = makeDiffuseMaterial(glm::vec3(0.0f), false);
  mirror.emission = emission;
  mirror.reflection = reflection;
  uint32_t m = addMaterial(scene, mirror, "emissive mirror");
  float w = 2.0f * kHalfWidth;
  // cross(+X, +Y) = +Z for the mirror at z = 0; cross(+Y, +X) = -Z for the one at z = gap.
  addQuad(scene, glm::vec3(-kHalfWidth, -kHalfWidth, 0.0f), glm::vec3(w, 0.0f, 0.0f),
          glm::vec3(0.0f, w, 0.0f), m);
  addQuad(scene, glm::vec3(-kHalfWidth, -kHalfWidth, gap), glm::vec3(0.0f, w, 0.0f),
          glm::vec3(w, 0.0f, 0.0f), m);
  scene.camera.position = glm::vec3(0.0f, 0.0f, 0.5f * gap);
  scene.camera.target = glm::vec3(0.0f);
  return scene;
}

Scene absorbingSlabScene(glm::vec3 absorption, float thickness, float ior, glm::vec3 background,
                         uint32_t flags) {
  Scene scene = emptyScene("absorbing slab");
  Material glass = makeDiffuseMaterial(glm::vec3(0.0f), false);
  glass.transmission = glm::vec3(1.0f);
  glass.reflection = (flags & gpu::MATERIAL_FRESNEL_DIELECTRIC) ? glm::vec3(1.0f) : glm::vec3(0.0f);
  glass.ior = ior;
  glass.absorption = absorption;
  glass.flags = flags;
  uint32_t m = addMaterial(scene, glass, "absorbing glass");
  float w = 2.0f * kHalfWidth;
  addQuad(scene, glm::vec3(-kHalfWidth, -kHalfWidth, 0.0f), glm::vec3(w, 0.0f, 0.0f),
          glm::vec3(0.0f, w, 0.0f), m);
  addQuad(scene, glm::vec3(-kHalfWidth, -kHalfWidth, -thickness), glm::vec3(0.0f, w, 0.0f),
          glm::vec3(w, 0.0f, 0.0f), m);
  scene.background = background;
  scene.camera.position = glm::vec3(0.0f, 0.0f, 1.0f);
  scene.camera.target = glm::vec3(0.0f);
  return scene;
}

}  // namespace curtain::oracle
