#include "gpu_geometry.h"

#include "primitives/primitive_kind.h"

namespace curtain {

GpuGeometry flattenGeometry(const Scene& scene, bool instancing) {
  GpuGeometry g;
  g.instancing = instancing;
  g.shutterOpen = scene.camera.shutterOpen;
  g.shutterClose = hasMotion(scene) ? scene.camera.shutterClose : scene.camera.shutterOpen;
  for (const PrimitiveKindOps& kind : primitiveKinds()) kind.flatten(scene, g);
  return g;
}

bool usesSurfaceAttributes(const Scene& scene) {
  if (!scene.textures.empty() || usesAlphaMask(scene)) return true;
  for (const MeshInstance& inst : scene.instances) {
    if (!scene.meshes[inst.mesh].colors.empty()) return true;
  }
  return false;
}

bool usesAlphaMask(const Scene& scene) {
  for (const MeshInstance& inst : scene.instances) {
    const uint32_t m = scene.meshes[inst.mesh].material;
    if (m < scene.materialTextures.size() &&
        scene.materialTextures[m].alphaMode == gpu::ALPHA_MODE_MASK) {
      return true;
    }
  }
  return false;
}

}  // namespace curtain
