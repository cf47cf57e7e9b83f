// The Scene: plain data that every importer produces and everything downstream reads (the BVH
// builder, the GPU upload, the CPU oracle). Nothing here knows which file format it came from;
// conventions that differ between formats (light falloff, normalised BRDFs) are explicit flags on
// the lights and materials (shaders/shared/gpu_types.h), never guessed from the file type.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "../../shaders/shared/config.h"
#include "../../shaders/shared/gpu_types.h"
#include "../../shaders/shared/push_constants.h"
#include "../../shaders/shared/dispersion.h"
#include "environment/environment_map.h"
#include "media/media.h"
#include "texture/texture.h"

namespace curtain {

using Material = gpu::Material;  // one definition, shared with the shaders
using Light = gpu::Light;

// An indexed triangle mesh in its own (object) space.
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // empty, or one per position
  std::vector<glm::vec2> uvs;      // empty, or one per position
  std::vector<uint32_t> indices;   // three per triangle, each < positions.size()
  uint32_t material = 0;           // index into Scene::materials
  // The visible face of an analytic area light (JSON "visible": true): it is seen, but the light
  // already lights the scene, so appendEmissiveTriangleLights does not make it triangle lights.
  bool lightSurface = false;
  // Vertex attributes for textures (after the fields above, so positional initialisers stay valid).
  std::vector<glm::vec2> uvs1;      // TEXCOORD_1: empty, or one per position
  std::vector<glm::vec4> colors;    // COLOR_0 as linear RGBA: empty, or one per position
  std::vector<glm::vec4> tangents;  // xyz tangent, w = +-1 handedness: empty, or one per position
};

// A mesh placed in the world. Motion blur (docs/distribution.md, "Motion") is keyframed as in
// Embree's multi-segment motion blur: motionKeys, when not empty, holds K + 1 >= 2 object-to-world
// transforms at the times open + k (close - open) / K of the camera's shutter (k = 0..K, K <=
// gpu::MOTION_MAX_SEGMENTS), and between two keys every vertex moves linearly from one key's
// position to the next. They replace objectToWorld while the shutter is open. A velocity adds
// the translation t * velocity at scene time t on top (with no keys it is the K = 1 case).
struct MeshInstance {
  uint32_t mesh = 0;                 // index into Scene::meshes
  glm::mat4 objectToWorld{1.0f};
  glm::vec3 velocity{0.0f};          // world-space translation per unit of scene time (motion blur)
  std::vector<glm::mat4> motionKeys{};  // empty, or K + 1 keys over the shutter (see above)
};

// A sphere's centre and radius at one motion key.
struct SphereKey {
  glm::vec3 center{0.0f};
  float radius = 1.0f;
};

struct SphereDesc {
  glm::vec3 center{0.0f};
  float radius = 1.0f;
  uint32_t material = 0;
  glm::vec3 velocity{0.0f};  // centre moves by velocity * t (motion blur)
  // Empty, or K + 1 keys over the shutter as for MeshInstance::motionKeys (centre and radius
  // move linearly between keys); they replace center and radius while the shutter is open.
  std::vector<SphereKey> motionKeys{};
};

// An open truncated cone between two disks (a cylinder when the radii are equal).
struct ConeDesc {
  glm::vec3 base{0.0f};
  float baseRadius = 1.0f;
  glm::vec3 apex{0.0f, 1.0f, 0.0f};
  float apexRadius = 0.0f;
  uint32_t material = 0;
};

// A height field (scenes/FORMAT.md "heightfields"): sample (x, z) lies at world
// origin + (extent.x * x / (width - 1), heightScale * heights[z * width + x], extent.y * z / (height - 1)),
// and each of the (width - 1) x (height - 1) cells is the bilinear patch through its four samples.
// Traced directly (shaders/lib/heightfield.glsl, host/core/heightfield/), never as triangles.
struct HeightfieldDesc {
  uint32_t width = 0;           // samples along x (>= 2)
  uint32_t height = 0;          // samples along z (>= 2)
  std::vector<float> heights;   // row-major, width * height, multiplied by heightScale
  glm::vec3 origin{0.0f};       // world position of sample (0, 0) at height 0
  glm::vec2 extent{1.0f};       // world size along x and z
  float heightScale = 1.0f;     // world units per unit of heights[]
  uint32_t material = 0;        // index into Scene::materials
  bool minMaxQuadtree = true;   // false: the walk visits every cell (benchmarks, tests)
};

struct Camera {
  glm::vec3 position{0.0f, 0.0f, 5.0f};  // eye point, world units
  glm::vec3 target{0.0f};                // a point the camera looks at
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // approximate up; re-orthogonalised
  float verticalFovRadians = 0.8f;       // full vertical field of view
  uint32_t projection = gpu::CAMERA_PINHOLE;
  float lensRadius = 0.0f;               // thin lens aperture radius, world units
  float focusDistance = 1.0f;            // distance to the plane in focus
  float shutterOpen = 0.0f;              // scene time at which the shutter opens
  float shutterClose = 0.0f;
  float fisheyeFovRadians = 3.14159265f; // full field of view of the fisheye projection
};

// What a render uses unless the command line overrides it.
struct RenderSettings {
  uint32_t width = 640;
  uint32_t height = 480;
  uint32_t samplesPerPixel = 16;
  uint32_t maxDepth = gpu::DEFAULT_MAX_DEPTH;
  float minContribution = gpu::DEFAULT_MIN_CONTRIBUTION;
  uint32_t seed = 1;
  // PNG and window only (EXR and PFM stay linear): 2^exposureEv times the radiance, then the
  // display transform gpu::TONEMAP_*. Whitted-era scenes keep a plain clamp; glTF files get
  // Khronos PBR Neutral, the glTF Sample Viewer's default, so they look like their screenshots.
  float exposureEv = 0.0f;
  uint32_t tonemap = gpu::TONEMAP_CLAMP;
  // Whether the scene gets the default sky whatever lights it has (applyDefaultEnvironment).
  // glTF: yes, since a glTF file has no environment of its own and its viewers (and the sample
  // models' screenshots) light every model by one on top of its punctual lights and emission;
  // the other formats: only when nothing else lights them (a Cornell box's light is an emissive
  // face, an NFF file's its point lights).
  bool skyByDefault = false;
};

// Light from outside the scene (docs/environment.md): none, a constant sky, or an equirectangular
// map (direction convention in shaders/shared/environment.h). It lights surfaces through shadow
// rays and is what a ray that leaves the scene sees; with ENV_NONE such a ray sees `background`.
struct EnvironmentDesc {
  uint32_t kind = gpu::ENV_NONE;
  glm::vec3 radiance{1.0f};   // ENV_CONSTANT: the radiance; ENV_MAP: a scale on every texel
  float rotationRadians = 0;  // about +Y, counter-clockwise seen from above
  std::string source;         // the map's file (ENV_MAP), for messages and `info`
  std::shared_ptr<const EnvironmentMap> map;  // ENV_MAP only
  // Lights the scene and is seen in reflections and refractions, but a camera ray that leaves the
  // scene sees `background` (Mitsuba's hide_emitters for this emitter): the default sky.
  bool hiddenFromCamera = false;
};

struct Scene {
  std::string source;                  // file it came from, or "<built-in: ...>"
  std::vector<Mesh> meshes;
  std::vector<MeshInstance> instances;
  std::vector<SphereDesc> spheres;
  std::vector<ConeDesc> cones;
  std::vector<Material> materials;
  std::vector<std::string> materialNames;  // parallel to materials
  std::vector<Light> lights;
  Camera camera;
  bool hasCamera = false;              // false: frame the bounds (frameSceneBounds)
  glm::vec3 background{0.0f};          // radiance of rays that leave the scene
  glm::vec3 ambient{0.0f};             // Whitted's ambient light, times the diffuse colour
  RenderSettings settings;
  std::vector<std::string> warnings;   // reported once by the front end (e.g. ignored extensions)
  std::vector<HeightfieldDesc> heightfields;  // after cones in primitive numbering
  EnvironmentDesc environment;
  std::vector<Texture> textures;               // core/texture/texture.h
  // Empty, or parallel to materials; materials past its end (added after a glTF include) have
  // no textures.
  std::vector<MaterialTextures> materialTextures;
  // Empty, or parallel to materials (materials past its end do not disperse): IOR as a function
  // of wavelength (shared/dispersion.h, docs/spectral.md); any dispersive one selects the
  // spectral kernel.
  std::vector<gpu::MaterialDispersion> dispersion;
  SceneMedia media;  // participating media (core/media/media.h, docs/media.md)
};

// A material with every weight zero and the given diffuse colour, normalised or classic.
Material makeDiffuseMaterial(glm::vec3 diffuse, bool normalized);

// Convenience constructors for lights; intensity semantics as in gpu::Light.
Light makePointLight(glm::vec3 position, glm::vec3 intensity, bool inverseSquare);
Light makeDirectionalLight(glm::vec3 direction, glm::vec3 irradiance);
Light makeSpotLight(glm::vec3 position, glm::vec3 direction, glm::vec3 intensity,
                    float innerConeRadians, float outerConeRadians);

// Axis-aligned bounds of all geometry in world space (empty scene: a unit box at the origin).
struct Bounds3 {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  void extend(glm::vec3 p) { min = glm::min(min, p); max = glm::max(max, p); }
  void extend(const Bounds3& b) { min = glm::min(min, b.min); max = glm::max(max, b.max); }
  // Inverted on any axis (an intersection of two boxes can be empty on y or z alone).
  bool empty() const { return glm::any(glm::greaterThan(min, max)); }
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 extent() const { return max - min; }
};
Bounds3 sceneBounds(const Scene& scene);

// Places the camera so that the scene's bounds fill the view (used when a file has no camera).
void frameSceneBounds(Scene& scene);

// True when something moves (a velocity or motion keys) and the shutter is open for a while.
bool hasMotion(const Scene& scene);

// True when nothing in the scene gives light: no light of any kind, no emissive material and no
// environment.
bool hasNoLight(const Scene& scene);
// The documented default: a uniform white environment of radiance 1, for a scene with no light
// or one whose settings.skyByDefault is set (and no environment). Returns whether it was applied.
bool applyDefaultEnvironment(Scene& scene);

// Total triangle count over all instances.
size_t triangleCount(const Scene& scene);

}  // namespace curtain
