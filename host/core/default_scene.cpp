#include "default_scene.h"

namespace curtain {

namespace {

uint32_t addMaterial(Scene& s, const std::string& name, const Material& m) {
  s.materials.push_back(m);
  s.materialNames.push_back(name);
  return uint32_t(s.materials.size() - 1);
}

// An n x n checkerboard of quads on y = 0 as geometry (two materials, two triangles per square),
// so that it needs no texture support and its edges are exact.
void addCheckerboard(Scene& s, glm::vec2 minXZ, glm::vec2 maxXZ, int n, uint32_t matA,
                     uint32_t matB) {
  Mesh a{"checker-red", {}, {}, {}, {}, matA};
  Mesh b{"checker-yellow", {}, {}, {}, {}, matB};
  glm::vec2 step = (maxXZ - minXZ) / float(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      Mesh& m = ((i + j) % 2 == 0) ? a : b;
      uint32_t base = uint32_t(m.positions.size());
      float x0 = minXZ.x + step.x * float(i), x1 = x0 + step.x;
      float z0 = minXZ.y + step.y * float(j), z1 = z0 + step.y;
      m.positions.insert(m.positions.end(), {{x0, 0, z0}, {x0, 0, z1}, {x1, 0, z1}, {x1, 0, z0}});
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  for (Mesh* m : {&a, &b}) {
    s.meshes.push_back(std::move(*m));
    s.instances.push_back(MeshInstance{uint32_t(s.meshes.size() - 1), glm::mat4(1.0f)});
  }
}

}  // namespace

Scene makeWhittedScene() {
  Scene s;
  s.source = "<built-in: whitted>";

  Material red = makeDiffuseMaterial({0.85f, 0.12f, 0.08f}, false);
  Material yellow = makeDiffuseMaterial({0.95f, 0.85f, 0.1f}, false);
  red.specular = yellow.specular = glm::vec3(0.1f);
  red.phongExponent = yellow.phongExponent = 10.0f;

  Material mirror = makeDiffuseMaterial({0.05f, 0.05f, 0.05f}, false);
  mirror.specular = glm::vec3(0.6f);
  mirror.phongExponent = 80.0f;
  mirror.reflection = glm::vec3(0.85f);

  // The glass sphere: reflection and refraction weighted by the exact dielectric Fresnel terms.
  Material glass = makeDiffuseMaterial({0.0f, 0.0f, 0.0f}, false);
  glass.specular = glm::vec3(0.7f);
  glass.phongExponent = 200.0f;
  glass.reflection = glm::vec3(1.0f);
  glass.transmission = glm::vec3(0.95f);
  glass.ior = 1.5f;
  glass.flags |= gpu::MATERIAL_FRESNEL_DIELECTRIC;

  uint32_t redId = addMaterial(s, "checker-red", red);
  uint32_t yellowId = addMaterial(s, "checker-yellow", yellow);
  uint32_t mirrorId = addMaterial(s, "mirror", mirror);
  uint32_t glassId = addMaterial(s, "glass", glass);

  addCheckerboard(s, {-6.0f, -10.0f}, {6.0f, 2.0f}, 12, redId, yellowId);
  s.spheres.push_back(SphereDesc{{-0.9f, 1.35f, -2.2f}, 1.0f, mirrorId});
  s.spheres.push_back(SphereDesc{{0.75f, 1.0f, -0.4f}, 0.8f, glassId});

  // Classic Whitted lights: constant intensity, no falloff.
  s.lights.push_back(makePointLight({-4.0f, 6.0f, 3.0f}, glm::vec3(0.55f), false));
  s.lights.push_back(makePointLight({5.0f, 8.0f, -1.0f}, glm::vec3(0.35f), false));

  s.camera.position = {0.0f, 1.6f, 4.2f};
  s.camera.target = {0.0f, 0.95f, -1.0f};
  s.camera.up = {0.0f, 1.0f, 0.0f};
  s.camera.verticalFovRadians = glm::radians(50.0f);
  s.hasCamera = true;
  s.background = {0.25f, 0.45f, 0.85f};
  s.ambient = {0.12f, 0.12f, 0.12f};
  return s;
}

}  // namespace curtain
