#include "effect_scenes.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/motion.h"
#include "oracle/analytic_scenes.h"

namespace curtain::test {

using oracle::addMaterial;
using oracle::addQuad;

namespace {

Scene baseScene(const char* name) {
  Scene scene;
  scene.source = std::string("<test: ") + name + ">";
  scene.hasCamera = true;
  scene.background = glm::vec3(0.05f, 0.07f, 0.1f);
  return scene;
}

uint32_t addFloor(Scene& scene, const Material& m, float halfWidth = 10.0f) {
  uint32_t id = addMaterial(scene, m, "floor");
  // cross(+Z, +X) = +Y: the floor faces up.
  addQuad(scene, glm::vec3(-halfWidth, 0.0f, -halfWidth), glm::vec3(0.0f, 0.0f, 2.0f * halfWidth),
          glm::vec3(2.0f * halfWidth, 0.0f, 0.0f), id);
  return id;
}

uint32_t diffuse(Scene& scene, glm::vec3 colour, const char* name) {
  return addMaterial(scene, makeDiffuseMaterial(colour, true), name);
}

// A unit cube mesh (12 triangles, outward winding) placed by one instance.
void addBox(Scene& scene, glm::vec3 lo, glm::vec3 hi, uint32_t material, glm::vec3 velocity) {
  Mesh mesh;
  mesh.name = "box";
  for (int i = 0; i < 8; ++i) {
    mesh.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  }
  // Each face as two triangles, counter-clockwise seen from outside.
  const uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    for (uint32_t k : {f[0], f[1], f[2], f[0], f[2], f[3]}) mesh.indices.push_back(k);
  }
  mesh.material = material;
  scene.meshes.push_back(mesh);
  MeshInstance inst;
  inst.mesh = uint32_t(scene.meshes.size() - 1);
  inst.velocity = velocity;
  scene.instances.push_back(inst);
}

// A UV sphere of radius 1 about the origin (`rings` x 2 `rings` quads), with its exact unit normals
// as vertex normals when `smooth`, placed by one instance at rest.
void addSphereMesh(Scene& scene, uint32_t rings, uint32_t material, bool smooth) {
  Mesh mesh;
  mesh.name = smooth ? "smooth sphere" : "faceted sphere";
  const uint32_t segments = 2 * rings;
  for (uint32_t i = 0; i <= rings; ++i) {
    const double theta = 3.14159265358979 * double(i) / rings;
    for (uint32_t j = 0; j <= segments; ++j) {
      const double phi = 2.0 * 3.14159265358979 * double(j) / segments;
      const glm::vec3 p(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                        float(-std::sin(theta) * std::sin(phi)));
      mesh.positions.push_back(p);
      if (smooth) mesh.normals.push_back(p);
    }
  }
  for (uint32_t i = 0; i < rings; ++i) {
    for (uint32_t j = 0; j < segments; ++j) {
      const uint32_t a = i * (segments + 1) + j, b = a + segments + 1;
      // Counter-clockwise seen from outside; the pole rows lose one degenerate triangle each.
      if (i > 0) for (uint32_t k : {a, b, a + 1}) mesh.indices.push_back(k);
      if (i + 1 < rings) for (uint32_t k : {a + 1, b, b + 1}) mesh.indices.push_back(k);
    }
  }
  mesh.material = material;
  scene.meshes.push_back(mesh);
  MeshInstance inst;
  inst.mesh = uint32_t(scene.meshes.size() - 1);
  scene.instances.push_back(inst);
}

}  // namespace

Scene spinningSphereScene(double spin, bool smooth) {
  Scene scene = baseScene("spinning sphere");
  addFloor(scene, makeDiffuseMaterial(glm::vec3(0.7f), true));
  Material shiny = makeDiffuseMaterial(glm::vec3(0.6f, 0.3f, 0.2f), true);
  shiny.specular = glm::vec3(0.4f);
  shiny.phongExponent = 40.0f;
  addSphereMesh(scene, 24, addMaterial(scene, shiny, "sphere"), smooth);
  // Radius 0.6 at (0, 0.7, 0), turned by `spin` radians about its own vertical axis over the
  // shutter (0: at rest); the axis is tilted 0.3 rad about +X so that no pole sits on it.
  TrsTransform open, close;
  open.translation = close.translation = {0.0, 0.7, 0.0};
  open.scale = close.scale = glm::dvec3(0.6);
  const glm::dquat tilt = glm::angleAxis(0.3, glm::dvec3(1, 0, 0));
  open.rotation = tilt;
  close.rotation = tilt * glm::angleAxis(spin, glm::dvec3(0, 1, 0));
  if (spin == 0.0) {
    scene.instances.back().objectToWorld = glm::mat4(open.matrix());
  } else {
    scene.instances.back().motionKeys = trsMotionKeys(open, close, segmentsForRotation(spin));
  }
  scene.lights.push_back(makePointLight({1.5f, 4.0f, 3.0f}, glm::vec3(30.0f), true));
  scene.camera.position = {0.0f, 1.2f, 3.0f};
  scene.camera.target = {0.0f, 0.6f, 0.0f};
  scene.camera.verticalFovRadians = 0.6f;
  scene.camera.shutterOpen = 0.0f;
  scene.camera.shutterClose = 1.0f;
  return scene;
}

Scene instancedScene() {
  Scene scene = baseScene("instanced");
  addFloor(scene, makeDiffuseMaterial(glm::vec3(0.7f), true));
  Material glass = makeDiffuseMaterial(glm::vec3(0.05f), true);
  glass.transmission = glm::vec3(0.85f);
  glass.reflection = glm::vec3(0.1f);
  glass.ior = 1.5f;
  addSphereMesh(scene, 12, addMaterial(scene, glass, "glass"), true);
  Material mirror = makeDiffuseMaterial(glm::vec3(0.2f, 0.1f, 0.05f), true);
  mirror.reflection = glm::vec3(0.7f);
  addBox(scene, glm::vec3(-0.5f), glm::vec3(0.5f), addMaterial(scene, mirror, "mirror"),
         glm::vec3(0.0f));
  const glm::dmat4 one(1.0);
  const glm::dmat4 turn = glm::rotate(one, 0.7, glm::normalize(glm::dvec3(1, 2, 3)));
  const glm::dmat4 stretch = glm::scale(one, glm::dvec3(1.6, 0.5, 0.9));
  const glm::dmat4 mirrored = glm::scale(one, glm::dvec3(-0.8, 0.8, 0.8));
  const glm::dmat4 placements[5] = {one, turn, stretch, mirrored, turn * stretch * mirrored};
  const uint32_t sphereMesh = scene.instances[1].mesh, boxMesh = scene.instances[2].mesh;
  scene.instances.resize(1);  // the floor; the two meshes are placed below
  for (int i = 0; i < 5; ++i) {
    for (uint32_t mesh : {sphereMesh, boxMesh}) {
      const double z = mesh == sphereMesh ? -1.2 : 1.0;
      const glm::dmat4 at = glm::translate(one, glm::dvec3(-4.0 + 2.0 * i, 0.9, z));
      const glm::dmat4 size = glm::scale(one, glm::dvec3(0.7));
      scene.instances.push_back(MeshInstance{mesh, glm::mat4(at * placements[i] * size)});
    }
  }
  scene.lights.push_back(makePointLight({2.0f, 6.0f, 4.0f}, glm::vec3(60.0f), true));
  scene.environment.kind = gpu::ENV_CONSTANT;
  scene.environment.radiance = glm::vec3(0.3f);
  scene.camera.position = {0.0f, 3.0f, 7.5f};
  scene.camera.target = {0.0f, 0.6f, 0.0f};
  scene.camera.verticalFovRadians = 0.75f;
  return scene;
}

Light makeAreaLight(uint32_t type, glm::vec3 centre, float size, glm::vec3 radiance) {
  Light l{};
  l.type = type;
  l.position = centre;
  l.intensity = radiance;
  l.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  l.radius = size;
  // cross(+X, +Z) = -Y: the rectangle emits downward.
  l.edgeU = glm::vec3(2.0f * size, 0.0f, 0.0f);
  l.edgeV = glm::vec3(0.0f, 0.0f, 2.0f * size);
  return l;
}

Scene softShadowScene(uint32_t lightType) {
  Scene scene = baseScene("soft shadow");
  addFloor(scene, makeDiffuseMaterial(glm::vec3(0.8f), true));
  scene.spheres.push_back({{0.0f, 0.8f, 0.0f}, 0.5f, diffuse(scene, {0.7f, 0.3f, 0.2f}, "ball")});
  // Irradiance on the floor below the light: pi L r^2 / (r^2 + h^2) ~ 0.3 L for these sizes.
  scene.lights.push_back(makeAreaLight(lightType, {0.3f, 2.6f, 0.2f}, 0.6f, glm::vec3(4.0f)));
  scene.camera.position = {0.0f, 3.5f, 4.5f};
  scene.camera.target = {0.0f, 0.4f, 0.0f};
  scene.camera.verticalFovRadians = 0.7f;
  return scene;
}

Scene glossyScene() {
  Scene scene = baseScene("glossy");
  Material metal = makeDiffuseMaterial(glm::vec3(0.1f), true);
  metal.reflection = glm::vec3(0.7f, 0.7f, 0.6f);
  metal.roughness = 0.35f;
  addFloor(scene, metal);
  Material ball = makeDiffuseMaterial(glm::vec3(0.05f), true);
  ball.reflection = glm::vec3(0.8f);
  ball.roughness = 0.6f;
  scene.spheres.push_back({{0.0f, 0.7f, 0.0f}, 0.7f, addMaterial(scene, ball, "rough mirror")});
  scene.spheres.push_back({{-1.6f, 0.5f, -0.5f}, 0.5f, diffuse(scene, {0.9f, 0.2f, 0.1f}, "red")});
  scene.spheres.push_back({{1.5f, 0.4f, 0.6f}, 0.4f, diffuse(scene, {0.1f, 0.4f, 0.9f}, "blue")});
  scene.lights.push_back(makePointLight({2.0f, 4.0f, 3.0f}, glm::vec3(30.0f), true));
  scene.lights.push_back(makeAreaLight(gpu::LIGHT_RECTANGLE, {-1.0f, 3.0f, 0.5f}, 0.5f, glm::vec3(3.0f)));
  scene.camera.position = {0.0f, 1.6f, 5.0f};
  scene.camera.target = {0.0f, 0.5f, 0.0f};
  scene.camera.verticalFovRadians = 0.7f;
  return scene;
}

Scene depthOfFieldScene() {
  Scene scene = baseScene("depth of field");
  addFloor(scene, makeDiffuseMaterial(glm::vec3(0.6f), true));
  // A back wall facing +Z: cross(+Y, +X) = -Z would face away, so edges (+X, +Y).
  uint32_t wall = diffuse(scene, {0.5f, 0.5f, 0.6f}, "wall");
  addQuad(scene, glm::vec3(-10.0f, 0.0f, -6.0f), glm::vec3(20.0f, 0.0f, 0.0f), glm::vec3(0.0f, 10.0f, 0.0f), wall);
  scene.spheres.push_back({{-0.9f, 0.5f, 2.0f}, 0.5f, diffuse(scene, {0.9f, 0.3f, 0.2f}, "near")});
  scene.spheres.push_back({{0.2f, 0.5f, 0.0f}, 0.5f, diffuse(scene, {0.3f, 0.9f, 0.3f}, "focused")});
  scene.spheres.push_back({{1.4f, 0.5f, -4.0f}, 0.5f, diffuse(scene, {0.2f, 0.4f, 0.9f}, "far")});
  scene.lights.push_back(makePointLight({1.0f, 5.0f, 4.0f}, glm::vec3(40.0f), true));
  scene.camera.position = {0.0f, 0.8f, 5.0f};
  scene.camera.target = {0.0f, 0.6f, 0.0f};
  scene.camera.verticalFovRadians = 0.6f;
  scene.camera.projection = gpu::CAMERA_THIN_LENS;
  scene.camera.lensRadius = 0.15f;
  scene.camera.focusDistance = 5.0f;
  return scene;
}

Scene motionBlurScene() {
  Scene scene = baseScene("motion blur");
  addFloor(scene, makeDiffuseMaterial(glm::vec3(0.7f), true));
  scene.spheres.push_back({{-1.5f, 0.5f, 0.0f}, 0.5f, diffuse(scene, {0.9f, 0.3f, 0.2f}, "fast"), {1.2f, 0.0f, 0.0f}});
  scene.spheres.push_back({{1.0f, 1.2f, -1.0f}, 0.4f, diffuse(scene, {0.2f, 0.8f, 0.3f}, "rising"), {0.0f, 0.6f, 0.3f}});
  addBox(scene, {0.3f, 0.05f, 0.8f}, {0.9f, 0.6f, 1.4f}, diffuse(scene, {0.3f, 0.4f, 0.9f}, "box"), {-0.8f, 0.0f, 0.0f});
  scene.lights.push_back(makePointLight({1.0f, 5.0f, 3.0f}, glm::vec3(40.0f), true));
  scene.camera.position = {0.0f, 2.0f, 5.0f};
  scene.camera.target = {0.0f, 0.5f, 0.0f};
  scene.camera.verticalFovRadians = 0.75f;
  scene.camera.shutterOpen = 0.25f;
  scene.camera.shutterClose = 1.25f;
  return scene;
}

Scene rotationBlurScene() {
  Scene scene = baseScene("rotation blur");
  addFloor(scene, makeDiffuseMaterial(glm::vec3(0.7f), true));
  // A bar about the origin, turned a quarter turn about +Y over the shutter and carried to
  // (0, 0.45, 0): 18 keys (segmentsForRotation), the chord error under 1e-3 of its length.
  addBox(scene, {-0.8f, -0.08f, -0.08f}, {0.8f, 0.08f, 0.08f}, diffuse(scene, {0.9f, 0.6f, 0.2f}, "bar"),
         glm::vec3(0.0f));
  TrsTransform open, close;
  open.translation = close.translation = {0.0, 0.45, 0.0};
  close.rotation = glm::angleAxis(0.5 * 3.14159265358979, glm::dvec3(0, 1, 0));
  scene.instances.back().motionKeys =
      trsMotionKeys(open, close, segmentsForRotation(rotationAngle(open.rotation, close.rotation)));
  // A sphere on a circular path about the bar's axis that doubles its radius: keyed centres and
  // radii.
  scene.spheres.push_back({{1.4f, 0.35f, 0.0f}, 0.2f, diffuse(scene, {0.2f, 0.5f, 0.9f}, "orbit")});
  for (uint32_t k = 0; k <= 8; ++k) {
    const float a = 1.2f * float(k) / 8.0f;
    scene.spheres.back().motionKeys.push_back(
        {{1.4f * std::cos(a), 0.35f, -1.4f * std::sin(a)}, 0.2f * (1.0f + float(k) / 8.0f)});
  }
  scene.lights.push_back(makePointLight({1.0f, 5.0f, 3.0f}, glm::vec3(40.0f), true));
  scene.camera.position = {0.0f, 2.5f, 4.0f};
  scene.camera.target = {0.0f, 0.4f, 0.0f};
  scene.camera.verticalFovRadians = 0.8f;
  scene.camera.shutterOpen = 0.5f;
  scene.camera.shutterClose = 1.5f;
  return scene;
}

Scene allAroundScene(uint32_t projection) {
  Scene scene = baseScene("all around");
  addFloor(scene, makeDiffuseMaterial(glm::vec3(0.6f), true));
  const glm::vec3 colours[6] = {{0.9f, 0.2f, 0.2f}, {0.9f, 0.7f, 0.2f}, {0.3f, 0.9f, 0.3f},
                                {0.2f, 0.8f, 0.9f}, {0.3f, 0.3f, 0.9f}, {0.8f, 0.3f, 0.8f}};
  for (int i = 0; i < 6; ++i) {
    const float a = float(i) * 1.0471976f + 0.3f;
    scene.spheres.push_back({{2.5f * std::sin(a), 0.6f + 0.3f * float(i % 2), 2.5f * std::cos(a)},
                             0.6f, diffuse(scene, colours[i], "ring")});
  }
  scene.lights.push_back(makePointLight({0.5f, 4.0f, 0.5f}, glm::vec3(40.0f), true));
  scene.background = glm::vec3(0.3f, 0.4f, 0.6f);
  scene.camera.position = {0.0f, 1.0f, 0.0f};
  scene.camera.target = {0.0f, 0.8f, -1.0f};
  scene.camera.projection = projection;
  scene.camera.fisheyeFovRadians = 220.0f * 3.14159265f / 180.0f;
  return scene;
}

Scene everyEffectScene() {
  Scene scene = softShadowScene(gpu::LIGHT_DISK);
  Material& floor = scene.materials[0];
  floor.reflection = glm::vec3(0.4f);
  floor.roughness = 0.4f;
  scene.spheres[0].velocity = glm::vec3(0.5f, 0.0f, 0.0f);
  scene.camera.shutterOpen = 0.0f;
  scene.camera.shutterClose = 1.0f;
  scene.camera.lensRadius = 0.08f;
  scene.camera.focusDistance = 5.0f;
  return scene;
}

}  // namespace curtain::test
