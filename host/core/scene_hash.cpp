#include "scene_hash.h"

#include <cstdio>
#include <vector>

#include "fnv1a.h"

namespace curtain {

namespace {

class Fnv1a : public Fnv1a64 {
 public:
  void flag(bool b) { pod(uint8_t(b ? 1 : 0)); }
};

static_assert(sizeof(gpu::Material) % 4 == 0 && sizeof(gpu::Light) % 4 == 0,
              "the shared GPU structs are 4-byte fields without implicit padding");
static_assert(sizeof(SphereKey) == 16 && sizeof(TextureRef) == 28);

void hashTextureRef(Fnv1a& h, const TextureRef& r) {
  h.pod(r.texture);
  h.pod(r.texCoord);
  h.pod(r.offset);
  h.pod(r.scale);
  h.pod(r.rotation);
}

}  // namespace

uint64_t sceneContentHash(const Scene& s) {
  Fnv1a h;
  h.pod(uint64_t(s.meshes.size()));
  for (const Mesh& m : s.meshes) {
    h.vec(m.positions);
    h.vec(m.normals);
    h.vec(m.uvs);
    h.vec(m.indices);
    h.pod(m.material);
    h.flag(m.lightSurface);
    h.vec(m.uvs1);
    h.vec(m.colors);
    h.vec(m.tangents);
  }
  h.pod(uint64_t(s.instances.size()));
  for (const MeshInstance& i : s.instances) {
    h.pod(i.mesh);
    h.pod(i.objectToWorld);
    h.pod(i.velocity);
    h.vec(i.motionKeys);
  }
  h.pod(uint64_t(s.spheres.size()));
  for (const SphereDesc& sp : s.spheres) {
    h.pod(sp.center);
    h.pod(sp.radius);
    h.pod(sp.material);
    h.pod(sp.velocity);
    h.vec(sp.motionKeys);
  }
  h.pod(uint64_t(s.cones.size()));
  for (const ConeDesc& c : s.cones) {
    h.pod(c.base);
    h.pod(c.baseRadius);
    h.pod(c.apex);
    h.pod(c.apexRadius);
    h.pod(c.material);
  }
  h.vec(s.materials);
  h.vec(s.lights);
  const Camera& c = s.camera;
  h.pod(c.position);
  h.pod(c.target);
  h.pod(c.up);
  h.pod(c.verticalFovRadians);
  h.pod(c.projection);
  h.pod(c.lensRadius);
  h.pod(c.focusDistance);
  h.pod(c.shutterOpen);
  h.pod(c.shutterClose);
  h.pod(c.fisheyeFovRadians);
  h.flag(s.hasCamera);
  h.pod(s.background);
  h.pod(s.ambient);
  h.pod(uint64_t(s.heightfields.size()));
  for (const HeightfieldDesc& f : s.heightfields) {
    h.pod(f.width);
    h.pod(f.height);
    h.vec(f.heights);
    h.pod(f.origin);
    h.pod(f.extent);
    h.pod(f.heightScale);
    h.pod(f.material);
    h.flag(f.minMaxQuadtree);
  }
  const EnvironmentDesc& e = s.environment;
  h.pod(e.kind);
  h.pod(e.radiance);
  h.pod(e.rotationRadians);
  h.flag(e.map != nullptr);
  if (e.map) {
    h.pod(e.map->width);
    h.pod(e.map->height);
    h.vec(e.map->texels);
  }
  h.pod(uint64_t(s.textures.size()));
  for (const Texture& t : s.textures) {
    h.pod(t.width);
    h.pod(t.height);
    h.vec(t.rgba);
    h.pod(t.sampler.wrapS);
    h.pod(t.sampler.wrapT);
    h.pod(t.sampler.magFilter);
    h.pod(t.sampler.minFilter);
    h.pod(t.sampler.mipmap);
    h.flag(t.srgb);
  }
  h.pod(uint64_t(s.materialTextures.size()));
  for (const MaterialTextures& m : s.materialTextures) {
    for (const TextureRef* r : m.slots()) hashTextureRef(h, *r);
    h.pod(m.normalScale);
    h.pod(m.occlusionStrength);
    h.pod(m.alphaMode);
    h.pod(m.alphaCutoff);
    h.pod(m.baseAlpha);
    h.flag(m.doubleSided);
    h.pod(m.baseColorFactor);
    h.pod(m.metallicFactor);
    h.pod(m.roughnessFactor);
    h.pod(m.emissiveFactor);
    h.pod(m.transmissionFactor);
    h.pod(m.specularFactor);
    h.pod(m.specularColorFactor);
  }
  // Only when present, so that the hash of a scene without media is what it was before them.
  if (usesMedia(s.media)) {
    h.pod(s.media.global);
    h.pod(uint64_t(s.media.interior.size()));
    for (const gpu::Medium& m : s.media.interior) h.pod(m);
  }
  // Only when present, so that the hash of a scene without dispersion is what it was before.
  if (!s.dispersion.empty()) {
    h.pod(uint64_t(s.dispersion.size()));
    for (const gpu::MaterialDispersion& d : s.dispersion) h.pod(d);
  }
  return h.value();
}

std::string hashHex(uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

}  // namespace curtain
