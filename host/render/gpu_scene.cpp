#include "gpu_scene.h"

namespace curtain {

namespace {

template <typename T>
Result<vk::Buffer> makeStorage(vk::Context& ctx, const std::vector<T>& data, const char* what) {
  if (data.empty()) return vk::Buffer{};  // left out: see gpu_scene.h
  Result<vk::Buffer> b = vk::Buffer::create(ctx, data.size() * sizeof(T),
                                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                            vk::MemoryKind::DeviceLocal, what);
  if (b.ok()) b->uploadVector(data);
  return b;
}

}  // namespace

std::vector<GpuBufferInfo> sceneBufferSizes(const Scene& scene, const GpuGeometry& g, const Bvh& bvh) {
  return {
      {"bvh nodes", bvh.nodes.size() * sizeof(gpu::BvhNode)},
      {"primitive refs", bvh.primRefs.size() * sizeof(uint32_t)},
      {"triangles", g.triangles.size() * sizeof(gpu::Triangle)},
      {"triangle normals", g.triangleNormals.size() * sizeof(gpu::TriangleNormals)},
      {"spheres", g.spheres.size() * sizeof(gpu::Sphere)},
      {"cones", g.cones.size() * sizeof(gpu::Cone)},
      {"materials", scene.materials.size() * sizeof(gpu::Material)},
      {"lights", scene.lights.size() * sizeof(gpu::Light)},
      {"sphere motion", g.sphereMotion.size() * sizeof(gpu::SphereMotion)},
      {"triangle motion", g.triangleMotion.size() * sizeof(gpu::TriangleMotion)},
      {"height fields", g.heightfields.size() * sizeof(gpu::Heightfield)},
      {"height field heights", g.heightfieldHeights.size() * sizeof(float)},
      {"height field quadtrees", g.heightfieldMinMax.size() * sizeof(glm::vec2)},
  };
}

Result<GpuScene> uploadScene(vk::Context& ctx, const Scene& scene, const GpuGeometry& g,
                             const Bvh& bvh) {
  GpuScene s;
#define CURTAIN_UPLOAD(field, data, what)                      \
  {                                                            \
    Result<vk::Buffer> b = makeStorage(ctx, data, what);       \
    if (!b.ok()) return b.error();                             \
    s.field = std::move(b.value());                            \
  }
  CURTAIN_UPLOAD(nodes, bvh.nodes, "BVH nodes")
  CURTAIN_UPLOAD(primRefs, bvh.primRefs, "primitive references")
  CURTAIN_UPLOAD(triangles, g.triangles, "triangles")
  CURTAIN_UPLOAD(triangleNormals, g.triangleNormals, "triangle normals")
  CURTAIN_UPLOAD(spheres, g.spheres, "spheres")
  CURTAIN_UPLOAD(cones, g.cones, "cones")
  CURTAIN_UPLOAD(materials, scene.materials, "materials")
  CURTAIN_UPLOAD(lights, scene.lights, "lights")
  CURTAIN_UPLOAD(sphereMotion, g.sphereMotion, "sphere motion")
  CURTAIN_UPLOAD(triangleMotion, g.triangleMotion, "triangle motion")
  CURTAIN_UPLOAD(heightfields, g.heightfields, "height fields")
  CURTAIN_UPLOAD(heightfieldHeights, g.heightfieldHeights, "height field heights")
  CURTAIN_UPLOAD(heightfieldMinMax, g.heightfieldMinMax, "height field quadtrees")
#undef CURTAIN_UPLOAD
  Result<vk::Buffer> placeholder = vk::Buffer::create(ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                      vk::MemoryKind::DeviceLocal, "placeholder");
  if (!placeholder.ok()) return placeholder.error();
  s.placeholder = std::move(placeholder.value());
  s.bufferSizes = sceneBufferSizes(scene, g, bvh);
  return s;
}

}  // namespace curtain
