#include "gpu_scene.h"

#include <cmath>

#include "../../shaders/shared/bindings.h"
#include "core/bvh_wide.h"
#include "core/heightfield/heightfield_grid.h"
#include "core/spectral/spectral_buffer.h"
#include "core/texture/texture_gpu.h"
#include "instance_levels.h"
#include "storage_limits.h"

namespace curtain {

namespace {

glm::vec3 relative(const glm::vec3& p, const glm::dvec3& o) { return glm::vec3(glm::dvec3(p) - o); }

// [lo, hi] - o, widened by 2^-23 of its larger end and one float step: the primitives it bounds
// move by their own rounding to nearest, at most half an ulp of a coordinate inside it, so they
// stay inside. Infinite bounds (an empty box) stay as they are.
void relativeInterval(float& lo, float& hi, double o) {
  double l = double(lo) - o, h = double(hi) - o;
  if (!std::isfinite(l) || !std::isfinite(h)) return;
  double pad = std::ldexp(std::max(std::abs(l), std::abs(h)), -23);
  lo = std::nextafter(float(l - pad), -INFINITY);
  hi = std::nextafter(float(h + pad), INFINITY);
}

void relativeBox(glm::vec3& lo, glm::vec3& hi, const glm::dvec3& o) {
  for (int a = 0; a < 3; ++a) relativeInterval(lo[a], hi[a], o[a]);
}

// The geometry, BVH and lights with every position taken relative to o (see uploadScene).
struct RelativeScene {
  GpuGeometry geometry;
  Bvh bvh;
  std::vector<gpu::Light> lights;
};

RelativeScene makeRelative(const GpuGeometry& g, const Bvh& bvh,
                           const std::vector<gpu::Light>& lights,
                           const std::vector<HeightfieldDesc>& heightfields, const glm::dvec3& o) {
  RelativeScene r{g, bvh, lights};
  for (gpu::Triangle& t : r.geometry.triangles) {
    t.v0 = relative(t.v0, o);
    t.v1 = relative(t.v1, o);
    t.v2 = relative(t.v2, o);
  }
  for (gpu::Sphere& s : r.geometry.spheres) s.center = relative(s.center, o);
  for (gpu::Cone& c : r.geometry.cones) {
    c.base = relative(c.base, o);
    c.apex = relative(c.apex, o);
  }
  // Height fields made anew around o from their samples: their float world heights are rounded
  // to the ulp of the world coordinate, which far from the origin is coarser than the field.
  CURTAIN_CHECK_EQ(heightfields.size(), g.heightfields.size());
  r.geometry.heightfields.clear();
  r.geometry.heightfieldHeights.clear();
  r.geometry.heightfieldMinMax.clear();
  for (const HeightfieldDesc& h : heightfields) {
    appendGpuHeightfield(h, r.geometry.heightfields, r.geometry.heightfieldHeights,
                         r.geometry.heightfieldMinMax, o);
  }
  for (BvhNode& n : r.bvh.nodes) relativeBox(n.boundsMin, n.boundsMax, o);
  for (gpu::Light& l : r.lights) l.position = relative(l.position, o);
  return r;
}

// How the kernels read a scene buffer: through a storage descriptor, or only through texel views
// (lib/scene_buffers.glsl, bindSceneTexels and the textures' texels).
enum class ReadAs { Storage, Texels };

template <typename T>
Result<vk::Buffer> makeStorage(vk::Context& ctx, const std::vector<T>& data, const char* what,
                               ReadAs readAs = ReadAs::Storage) {
  if (data.empty()) return vk::Buffer{};  // left out: see gpu_scene.h
  // A storage descriptor covers the whole buffer, so the buffer must fit the device's range
  // (the Vulkan minimum is 2^27 bytes; lavapipe allows 2^27, most GPUs 2^32 - 1 or more). A
  // buffer read only through texel views is bounded by maxTexelBufferElements instead, which
  // uploadScene checks per view before any upload.
  const uint64_t bytes = uint64_t(data.size()) * sizeof(T);
  const uint64_t range = ctx.properties().limits.maxStorageBufferRange;
  if (readAs == ReadAs::Storage && bytes > range) {
    return Error{std::string("the scene's ") + what + " buffer needs " + std::to_string(bytes) +
                 " bytes, more than this device's " + std::to_string(range) +
                 " (maxStorageBufferRange)"};
  }
  // A buffer read through texel views only is texel-only, which lets vk::Buffer keep its size off
  // a power of two; a storage buffer keeps the size asked (kernels read its length()).
  const VkBufferUsageFlags usage =
      readAs == ReadAs::Texels
          ? VkBufferUsageFlags(VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT)
          : VkBufferUsageFlags(VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                               VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
  Result<vk::Buffer> b =
      vk::Buffer::create(ctx, data.size() * sizeof(T), usage, vk::MemoryKind::DeviceLocal, what);
  if (b.ok()) b->uploadVector(data);
  return b;
}

}  // namespace

void bindSceneTexels(vk::Kernel& kernel, const GpuScene& g) {
  // The formats whose texel sizes make the strides WIDE_NODE_TEXELS, TRIANGLE_TEXELS,
  // TRIANGLE_NORMALS_TEXELS, INSTANCE_TEXELS, SPHERE_TEXELS
  // and CONE_TEXELS of shared/gpu_types.h (asserted in core/gpu_layout_checks.cpp).
  kernel.bindTexels(gpu::BINDING_NODES, g.boundTexels(g.nodes), VK_FORMAT_R32G32B32A32_UINT);
  kernel.bindTexels(gpu::BINDING_PRIM_REFS, g.boundTexels(g.primRefs), VK_FORMAT_R32_UINT);
  kernel.bindTexels(gpu::BINDING_TRIANGLES, g.boundTexels(g.triangles), VK_FORMAT_R32G32B32A32_UINT);
  kernel.bindTexels(gpu::BINDING_SPHERES, g.boundTexels(g.spheres), VK_FORMAT_R32G32_UINT);
  kernel.bindTexels(gpu::BINDING_CONES, g.boundTexels(g.cones), VK_FORMAT_R32G32_UINT);
  kernel.bindTexels(gpu::BINDING_INSTANCES, g.boundTexels(g.instances), VK_FORMAT_R32G32B32A32_UINT);
  kernel.bindTexels(gpu::BINDING_TRIANGLE_NORMALS, g.boundTexels(g.triangleNormals),
                    VK_FORMAT_R32G32B32A32_UINT);
}

void bindSceneTextures(vk::Kernel& kernel, const GpuScene& g) {
  kernel.bind(gpu::BINDING_VERTEX_ATTRIBUTES, g.bound(g.triangleAttributes));
  kernel.bind(gpu::BINDING_TEXTURE_INFOS, g.bound(g.textureInfos));
  kernel.bind(gpu::BINDING_MATERIAL_TEXTURES, g.bound(g.materialTextures));
  kernel.bindTexels(gpu::BINDING_TEXELS, g.boundTexels(g.texels), VK_FORMAT_R8G8B8A8_UNORM);
}

namespace {

// The element counts of the buffers whose contents depend on the BVH's levels (the rest are the
// geometry's own arrays).
struct LevelCounts {
  size_t wideNodes, primRefs, triangles, triangleNormals, triangleAttributes, instances;
};

// Payload sizes of every scene buffer.
std::vector<GpuBufferInfo> bufferSizes(const Scene& scene, const GpuGeometry& g,
                                       const LevelCounts& n) {
  return {
      {"bvh nodes", n.wideNodes * sizeof(gpu::WideBvhNode)},
      {"primitive refs", n.primRefs * sizeof(uint32_t)},
      {"triangles", n.triangles * sizeof(gpu::Triangle)},
      {"triangle normals", n.triangleNormals * sizeof(gpu::TriangleNormals)},
      {"spheres", g.spheres.size() * sizeof(gpu::Sphere)},
      {"cones", g.cones.size() * sizeof(gpu::Cone)},
      {"materials", scene.materials.size() * sizeof(gpu::Material)},
      {"lights", scene.lights.size() * sizeof(gpu::Light)},
      {"media", usesMedia(scene.media) ? (1 + scene.materials.size()) * sizeof(gpu::Medium) : 0},
      {"sphere motion", g.sphereMotion.size() * sizeof(gpu::SphereMotion)},
      {"triangle motion", g.triangleMotion.size() * sizeof(gpu::TriangleMotion)},
      {"height fields", g.heightfields.size() * sizeof(gpu::Heightfield)},
      {"height field heights", g.heightfieldHeights.size() * sizeof(float)},
      {"height field quadtrees", g.heightfieldMinMax.size() * sizeof(glm::vec2)},
      {"triangle attributes", n.triangleAttributes * sizeof(gpu::TriangleAttributes)},
      {"instances", n.instances * sizeof(gpu::Instance)},
  };
}

}  // namespace

std::vector<GpuBufferInfo> sceneBufferSizes(const Scene& scene, const GpuGeometry& g,
                                            const Bvh& bvh, const std::vector<Bvh>& meshBvhs) {
  Result<WideBvh> w = collapseToWide(bvh);  // 0 nodes if it cannot be made: uploadScene says why
  if (w.ok() && !g.instances.empty() && meshBvhs.size() == g.instancedMeshes.size()) {
    Result<InstanceLevels> l = mergeInstanceLevels(g, w.value(), bvh.primRefs, meshBvhs, {});
    if (l.ok()) {
      return bufferSizes(scene, g,
                         {l->nodes.size(), l->primRefs.size(), l->triangles.size(),
                          l->triangleNormals.size(), l->triangleAttributes.size(),
                          l->instances.size()});
    }
  }
  return bufferSizes(scene, g,
                     {w.ok() ? w->nodes.size() : 0, bvh.primRefs.size(), g.triangles.size(),
                      g.triangleNormals.size(), g.triangleAttributes.size(), 0});
}

Result<GpuScene> uploadScene(vk::Context& ctx, const Scene& scene, const GpuGeometry& geometry,
                             const Bvh& worldBvh, const glm::dvec3& worldOrigin,
                             const std::vector<Bvh>& meshBvhs) {
  GpuScene s;
  s.worldOrigin = worldOrigin;
  RelativeScene moved;
  const bool translate = worldOrigin != glm::dvec3(0.0);
  if (translate) {
    moved = makeRelative(geometry, worldBvh, scene.lights, scene.heightfields, worldOrigin);
  }
  const GpuGeometry& g = translate ? moved.geometry : geometry;
  const Bvh& bvh = translate ? moved.bvh : worldBvh;
  const std::vector<gpu::Light>& lights = translate ? moved.lights : scene.lights;
  Result<WideBvh> wide = collapseToWide(bvh);
  if (!wide.ok()) return makeError(scene.source, wide.error().message);
  // Two levels: both trees, and the instanced meshes' triangles after the world ones.
  InstanceLevels levels;
  const bool twoLevel = !g.instances.empty();
  if (twoLevel) {
    if (meshBvhs.size() != g.instancedMeshes.size()) {
      return makeError(scene.source, "internal: the instanced meshes' BVHs were not built");
    }
    Result<InstanceLevels> merged =
        mergeInstanceLevels(g, wide.value(), bvh.primRefs, meshBvhs, worldOrigin);
    if (!merged.ok()) return makeError(scene.source, merged.error().message);
    levels = std::move(merged.value());
  }
  const std::vector<gpu::WideBvhNode>& nodes = twoLevel ? levels.nodes : wide->nodes;
  const std::vector<uint32_t>& primRefs = twoLevel ? levels.primRefs : bvh.primRefs;
  const std::vector<gpu::Triangle>& triangles = twoLevel ? levels.triangles : g.triangles;
  const std::vector<gpu::TriangleNormals>& normals =
      twoLevel ? levels.triangleNormals : g.triangleNormals;
  const std::vector<gpu::TriangleAttributes>& attributes =
      twoLevel ? levels.triangleAttributes : g.triangleAttributes;
  // The texel views must fit the device's limit (lavapipe: 2^27 texels; the Vulkan minimum 2^16).
  const uint64_t maxTexels = ctx.properties().limits.maxTexelBufferElements;
  const struct {
    const char* what;
    uint64_t texels;
  } views[] = {{"4-wide BVH nodes", uint64_t(gpu::WIDE_NODE_TEXELS) * nodes.size()},
               {"primitive references", primRefs.size()},
               {"triangles", uint64_t(gpu::TRIANGLE_TEXELS) * triangles.size()},
               {"spheres", uint64_t(gpu::SPHERE_TEXELS) * g.spheres.size()},
               {"cones", uint64_t(gpu::CONE_TEXELS) * g.cones.size()},
               {"instances", uint64_t(gpu::INSTANCE_TEXELS) * levels.instances.size()},
               {"triangle normals", uint64_t(gpu::TRIANGLE_NORMALS_TEXELS) * normals.size()}};
  for (const auto& v : views) {
    if (v.texels > maxTexels) {
      return makeError(scene.source, std::string("the scene's ") + v.what + " need " +
                                         std::to_string(v.texels) +
                                         " texels, more than this device's " +
                                         std::to_string(maxTexels) + " (maxTexelBufferElements)");
    }
  }
#define CURTAIN_UPLOAD_AS(field, data, what, readAs)             \
  {                                                              \
    Result<vk::Buffer> b = makeStorage(ctx, data, what, readAs); \
    if (!b.ok()) return b.error();                               \
    s.field = std::move(b.value());                              \
  }
#define CURTAIN_UPLOAD(field, data, what) CURTAIN_UPLOAD_AS(field, data, what, ReadAs::Storage)
  CURTAIN_UPLOAD_AS(nodes, nodes, "BVH nodes", ReadAs::Texels)
  CURTAIN_UPLOAD_AS(primRefs, primRefs, "primitive references", ReadAs::Texels)
  CURTAIN_UPLOAD_AS(triangles, triangles, "triangles", ReadAs::Texels)
  CURTAIN_UPLOAD_AS(triangleNormals, normals, "triangle normals", ReadAs::Texels)
  CURTAIN_UPLOAD_AS(instances, levels.instances, "instances", ReadAs::Texels)
  CURTAIN_UPLOAD_AS(spheres, g.spheres, "spheres", ReadAs::Texels)
  CURTAIN_UPLOAD_AS(cones, g.cones, "cones", ReadAs::Texels)
  CURTAIN_UPLOAD(materials, scene.materials, "materials")
  CURTAIN_UPLOAD(lights, lights, "lights")
  const std::vector<gpu::Medium> mediaRecords =
      makeMediaGpuData(scene.media, scene.materials.size(), worldOrigin);
  CURTAIN_UPLOAD(media, mediaRecords, "media")
  CURTAIN_UPLOAD(sphereMotion, g.sphereMotion, "sphere motion")
  CURTAIN_UPLOAD(triangleMotion, g.triangleMotion, "triangle motion")
  CURTAIN_UPLOAD(heightfields, g.heightfields, "height fields")
  CURTAIN_UPLOAD(heightfieldHeights, g.heightfieldHeights, "height field heights")
  CURTAIN_UPLOAD(heightfieldMinMax, g.heightfieldMinMax, "height field quadtrees")
  CURTAIN_UPLOAD(triangleAttributes, attributes, "triangle attributes")
  const std::vector<glm::vec4> spectral = makeSpectralGpuData(scene);  // docs/spectral.md
  CURTAIN_UPLOAD(dispersion, spectral, "spectral tables and dispersion")
  // Vertex colours alone need the material slots too (every slot empty).
  if (usesSurfaceAttributes(scene)) {
    CURTAIN_TRY(checkTexturesFit(scene, maxTexels));
    Result<TextureGpuData> t = makeTextureGpuData(scene);
    if (!t.ok()) return t.error();
    if (t->texelCount() > maxTexels) {
      return makeError(scene.source, "the scene's textures need " +
                                         std::to_string(t->texelCount()) +
                                         " texels, more than this device's " +
                                         std::to_string(maxTexels) + " (maxTexelBufferElements)");
    }
    CURTAIN_UPLOAD(textureInfos, t->infos, "texture infos")
    CURTAIN_UPLOAD_AS(texels, t->texels, "texels", ReadAs::Texels)
    CURTAIN_UPLOAD(materialTextures, t->materials, "material textures")
  }
#undef CURTAIN_UPLOAD
#undef CURTAIN_UPLOAD_AS
  Result<vk::Buffer> placeholder = vk::Buffer::create(
      ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
      vk::MemoryKind::DeviceLocal, "placeholder");
  if (!placeholder.ok()) return placeholder.error();
  s.placeholder = std::move(placeholder.value());
  Result<vk::Buffer> texelPlaceholder = vk::Buffer::create(
      ctx, 16, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, vk::MemoryKind::DeviceLocal,
      "texel placeholder");
  if (!texelPlaceholder.ok()) return texelPlaceholder.error();
  s.texelPlaceholder = std::move(texelPlaceholder.value());
  s.bufferSizes = bufferSizes(scene, g,
                              {nodes.size(), primRefs.size(), triangles.size(), normals.size(),
                               attributes.size(), levels.instances.size()});
  return s;
}

}  // namespace curtain
