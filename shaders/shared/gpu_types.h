// GPU struct layouts shared by C++ and GLSL (scalar block layout: GL_EXT_scalar_block_layout on
// the GLSL side, so a vec3 is 12 bytes with 4-byte alignment, exactly as glm::vec3). The host pins
// every size and offset with static_assert in host/core/gpu_layout_checks.cpp.
#ifndef CURTAIN_SHARED_GPU_TYPES_H
#define CURTAIN_SHARED_GPU_TYPES_H
#include "bridge.h"
#include "environment.h"
CURTAIN_BEGIN_SHARED

// ---- Primitive references -------------------------------------------------------------------
// BVH leaves index primRefs[]; each reference packs the primitive kind into the top 3 bits and the
// index into that kind's buffer into the low 29 bits.
CURTAIN_CONST(uint, PRIM_KIND_SHIFT, 29u);
CURTAIN_CONST(uint, PRIM_INDEX_MASK, 0x1FFFFFFFu);
CURTAIN_CONST(uint, PRIM_TRIANGLE, 0u);
CURTAIN_CONST(uint, PRIM_SPHERE, 1u);
CURTAIN_CONST(uint, PRIM_CONE, 2u);
CURTAIN_CONST(uint, PRIM_HEIGHTFIELD, 3u);
CURTAIN_CONST(uint, PRIM_INSTANCE, 4u);  // an Instance: a mesh's own tree, placed by a transform
CURTAIN_CONST(uint, INVALID_INDEX, 0xFFFFFFFFu);

// A node of the 4-wide BVH the traversal reads (lib/bvh.glsl; built by core/bvh_wide.h from the
// host's binary tree), 112 bytes, read as WIDE_NODE_TEXELS RGBA32UI texels. Component k of each
// member belongs to child slot k: the six box coordinates as float bits, SoA so that one fetch gives
// one coordinate of all four boxes; then the child words: an interior child's wide node index
// (count bits 0), a leaf's packed (first | count << BVH_PACKED_COUNT_SHIFT) over the primitive
// references, or BVH_WIDE_EMPTY for an unused slot. Node 0 is the root.
struct WideBvhNode {
  uvec4 minX;
  uvec4 minY;
  uvec4 minZ;
  uvec4 maxX;
  uvec4 maxY;
  uvec4 maxZ;
  uvec4 children;
};
CURTAIN_CONST(uint, WIDE_NODE_TEXELS, 7u);  // RGBA32UI texels per WideBvhNode
CURTAIN_CONST(uint, WIDE_NODE_CHILDREN, 4u);

// Texel strides of the primitives the traversal reads through texel views (lib/scene_buffers.glsl):
// a Triangle is 3 RGBA32UI texels, a Sphere 3 RG32UI texels, a Cone 5 RG32UI texels.
CURTAIN_CONST(uint, TRIANGLE_TEXELS, 3u);
CURTAIN_CONST(uint, SPHERE_TEXELS, 3u);
CURTAIN_CONST(uint, CONE_TEXELS, 5u);
CURTAIN_CONST(uint, INSTANCE_TEXELS, 7u);
CURTAIN_CONST(uint, TRIANGLE_NORMALS_TEXELS, 3u);  // RGBA32UI texels per TriangleNormals

// A placed copy of a mesh in the two-level BVH (docs/instancing.md), 112 bytes, read as
// INSTANCE_TEXELS RGBA32UI texels. The top-level tree's leaves reference instances
// (PRIM_INSTANCE); the traversal maps the ray into the mesh's space with worldToObject (without
// normalising the direction, so t is the same in both spaces) and walks the mesh's own tree,
// whose root child word is meshRoot. Rows are affine 3x4 maps, x' = dot(row.xyz, x) + row.w, in
// the GPU's camera-relative world (render/gpu_scene.h). Normals go to world space by the
// transpose of worldToObject's linear part.
struct Instance {
  vec4 worldToObject[3];
  vec4 objectToWorld[3];
  uint meshRoot;   // child word (a wide node index) of the root of the mesh's tree
  uint mesh;       // which instanced mesh (GpuGeometry::instancedMeshes): for `info` and tests
  uint reserved0;
  uint reserved1;
};

// A world-space triangle, 48 bytes. Vertices (not edges) are stored because the watertight test
// (Woop, Benthin & Wald 2013) needs them to decide shared edges identically from both sides.
struct Triangle {
  vec3 v0;
  uint material;
  vec3 v1;
  uint flags;  // TRIANGLE_* below
  vec3 v2;
  uint motionFirstKey;  // moving triangles: its first TriangleMotion entry (see below)
};
CURTAIN_CONST(uint, TRIANGLE_HAS_NORMALS, 1u);  // shading normals in triangleNormals[same index]
// flags >> TRIANGLE_MOTION_SHIFT: its number of motion segments K (0: it does not move).
CURTAIN_CONST(uint, TRIANGLE_MOTION_SHIFT, 8u);

// Per-vertex shading normals, parallel to the triangle buffer; only made when a mesh has normals.
// 48 bytes, read as TRIANGLE_NORMALS_TEXELS RGBA32UI texels: padded so that three texels hold one
// triangle's normals and the view reaches as many triangles as the triangle view does (a 36-byte
// record needs nine R32UI texels: lavapipe's 2^27 texels would stop at 14.9M triangles).
struct TriangleNormals {
  vec3 n0;
  float pad0;
  vec3 n1;
  float pad1;
  vec3 n2;
  float pad2;
};

// Per-vertex surface attributes of a triangle for textures and vertex colours (glTF TEXCOORD_0,
// TEXCOORD_1 and COLOR_0 as linear RGBA), parallel to the triangle buffer; made only when the
// scene has textures or vertex colours (FEATURE_TEXTURES). A mesh without a set has uv (0, 0)
// and colour (1, 1, 1, 1). tangent: glTF TANGENT in world space (xyz) with its handedness (w,
// negated under a mirroring transform), or all zero when the mesh has none (the shader then
// derives one from the normal texture's uvs, docs/textures.md). 144 bytes.
struct TriangleAttributes {
  vec2 uv0[3];
  vec2 uv1[3];
  vec4 color[3];
  vec4 tangent[3];
};

// An analytic sphere, 24 bytes.
struct Sphere {
  vec3 center;
  float radius;
  uint material;
  uint motion;  // (K << SPHERE_MOTION_SHIFT) | first SphereMotion entry; 0: it does not move
};
CURTAIN_CONST(uint, SPHERE_MOTION_SHIFT, 24u);
CURTAIN_CONST(uint, SPHERE_MOTION_FIRST_MASK, 0xFFFFFFu);

// An open truncated cone (NFF "c"): a cylinder when both radii are equal. 40 bytes.
struct Cone {
  vec3 base;
  float baseRadius;
  vec3 apex;
  float apexRadius;
  uint material;
  uint flags;
};

// A height field traced directly (shaders/lib/heightfield.glsl): samples on a regular grid over
// the xz plane, (width - 1) x (height - 1) cells, each the bilinear patch through its 4 corners.
// Its world heights are heightfieldHeights[heightOffset + z * width + x]; its min-max quadtree
// (one (min, max) per 2^k x 2^k block of cells, level 0 = single cells) is
// heightfieldMinMax[levelOffset[k] + bz * levelWidth(k) + bx], levelWidth(k) = ceil(cells / 2^k).
// 136 bytes.
CURTAIN_CONST(uint, HEIGHTFIELD_MAX_LEVELS, 16u);  // 2^15 cells per side at most
CURTAIN_CONST(uint, HEIGHTFIELD_NO_QUADTREE, 1u);  // flags: plain DDA over every cell (benchmarks)
struct Heightfield {
  vec3 origin;      // world position of sample (0, 0) at height 0
  uint width;       // samples along x (>= 2)
  vec3 boundsMin;   // world bounds of the whole field
  uint height;      // samples along z (>= 2)
  vec3 boundsMax;
  uint heightOffset;
  vec2 cellSize;    // world size of one cell along x and z
  uint levels;      // quadtree levels; the last one is a single block
  uint material;
  uint flags;       // HEIGHTFIELD_*
  uint pad0;
  uint levelOffset[HEIGHTFIELD_MAX_LEVELS];
};

// ---- Materials ------------------------------------------------------------------------------
// Two material models share the struct. Classic Whitted (NFF, Curtain JSON, OBJ):
//   L = emission + ambient*diffuse + sum_lights V * (diffuse term + specular term)
//     + R * L_reflected + T * L_refracted
// where R and T are the constant weights `reflection` and `transmission`, unless a flag makes
// them depend on the angle (exact dielectric Fresnel, or Schlick for conductors).
// MATERIAL_GLTF: the glTF 2.0 metallic-roughness BRDF (shaders/lib/gltf_brdf.glsl), where
// diffuse is the base colour, metallic and roughness are the factors, specular is
// KHR_materials_specular's colour and specularWeight its factor, transmission.x the
// KHR_materials_transmission factor; reflection and phongExponent are not read.
struct Material {
  vec3 diffuse;        // kd (albedo when MATERIAL_NORMALIZED)
  float phongExponent; // shininess p of the cos^p highlight
  vec3 specular;       // ks of the highlight from lights
  float ior;           // index of refraction inside the surface (outside is 1)
  vec3 reflection;     // kr: mirror reflection weight (F0 for MATERIAL_SCHLICK_CONDUCTOR)
  float roughness;     // glossy lobe width (0 = perfect mirror); distribution effects only
  vec3 transmission;   // kt: refraction weight
  uint flags;          // MATERIAL_* below
  vec3 absorption;     // Beer-Lambert sigma_a per unit length inside the volume
  float metallic;      // MATERIAL_GLTF: metallicFactor (a continuous mix); else 0
  vec3 emission;       // emitted radiance
  float specularWeight;  // MATERIAL_GLTF: KHR_materials_specular specularFactor; else 0
};
// R = reflection * F and T = transmission * (1 - F) with the exact dielectric Fresnel F(ior).
CURTAIN_CONST(uint, MATERIAL_FRESNEL_DIELECTRIC, 1u);
// R = Schlick(F0 = reflection, cos) (glTF metals); no transmission.
CURTAIN_CONST(uint, MATERIAL_SCHLICK_CONDUCTOR, 2u);
// Transmission without refraction (glTF transmission without KHR_materials_volume).
CURTAIN_CONST(uint, MATERIAL_THIN_WALLED, 4u);
// Energy-normalised BRDFs: diffuse/pi and (p+2)/(2 pi) cos^p. Without it, classic Whitted terms.
CURTAIN_CONST(uint, MATERIAL_NORMALIZED, 8u);
// The glTF 2.0 BRDF (see above); always with MATERIAL_NORMALIZED, never with the two Fresnel flags.
CURTAIN_CONST(uint, MATERIAL_GLTF, 16u);

// ---- Lights ---------------------------------------------------------------------------------
CURTAIN_CONST(uint, LIGHT_POINT, 0u);
CURTAIN_CONST(uint, LIGHT_SPOT, 1u);
CURTAIN_CONST(uint, LIGHT_DIRECTIONAL, 2u);
CURTAIN_CONST(uint, LIGHT_RECTANGLE, 3u);
CURTAIN_CONST(uint, LIGHT_DISK, 4u);
CURTAIN_CONST(uint, LIGHT_SPHERE, 5u);
CURTAIN_CONST(uint, LIGHT_TRIANGLE, 6u);  // an emissive triangle: position v0, edges v1-v0, v2-v0
// Radiant intensity with 1/d^2 falloff (glTF). Without it the light does not fall off (NFF).
CURTAIN_CONST(uint, LIGHT_INVERSE_SQUARE, 1u);

struct Light {
  vec3 position;      // point, spot; centre of area lights
  uint type;          // LIGHT_*
  vec3 direction;     // unit direction the light travels (spot axis, directional)
  uint flags;         // LIGHT_INVERSE_SQUARE
  vec3 intensity;     // W/sr (point, spot), W/m^2 (directional), radiance (area lights)
  float spotCosInner; // cos of the inner cone angle (full intensity inside)
  vec3 edgeU;         // rectangle: first full edge (position is the centre); triangle: v1 - v0
  float spotCosOuter; // cos of the outer cone angle (zero outside)
  vec3 edgeV;         // rectangle: second full edge; triangle: v2 - v0 (disk: normal = direction)
  float radius;       // disk and sphere lights
};

// ---- Camera and frame -----------------------------------------------------------------------
CURTAIN_CONST(uint, CAMERA_PINHOLE, 0u);
CURTAIN_CONST(uint, CAMERA_THIN_LENS, 1u);
CURTAIN_CONST(uint, CAMERA_FISHEYE, 2u);
CURTAIN_CONST(uint, CAMERA_EQUIRECTANGULAR, 3u);
CURTAIN_CONST(uint, CAMERA_DOME, 4u);

struct CameraParams {
  vec3 position;        // eye point, world units
  uint projection;      // CAMERA_*
  vec3 forward;         // unit view direction
  float tanHalfFovY;    // tan(vertical field of view / 2)
  vec3 right;           // unit, image +x
  float aspect;         // width / height
  vec3 up;              // unit, image +y
  float lensRadius;     // thin lens aperture radius (0 = pinhole)
  float focusDistance;  // distance along forward to the plane in focus
  float shutterOpen;    // shutter interval, scene time units
  float shutterClose;
  float fisheyeFov;     // full field of view of the fisheye, radians
};

// Sample-table dimensions (docs/distribution.md). Light and gloss have one table per bounce for
// the first SAMPLE_TABLE_BOUNCES bounces; deeper bounces reuse the last one with another shift.
CURTAIN_CONST(uint, SAMPLE_DIM_PIXEL, 0u);
CURTAIN_CONST(uint, SAMPLE_DIM_LENS, 1u);
CURTAIN_CONST(uint, SAMPLE_DIM_TIME, 2u);
CURTAIN_CONST(uint, SAMPLE_DIM_LIGHT, 3u);  // 3..6
CURTAIN_CONST(uint, SAMPLE_DIM_GLOSS, 7u);  // 7..10
CURTAIN_CONST(uint, SAMPLE_TABLE_BOUNCES, 4u);
// The hero wavelength's u (x; docs/spectral.md), made only for spectral scenes: whether the table
// exists is also the kernel's run-time test for spectral transport.
CURTAIN_CONST(uint, SAMPLE_DIM_WAVELENGTH, 11u);
CURTAIN_CONST(uint, SAMPLE_DIM_COUNT, 12u);
CURTAIN_CONST(uint, BLUE_NOISE_MASK_SIZE, 64u);

CURTAIN_CONST(uint, SAMPLER_RANDOM, 0u);
CURTAIN_CONST(uint, SAMPLER_STRATIFIED, 1u);
CURTAIN_CONST(uint, SAMPLER_BLUE_NOISE, 2u);
CURTAIN_CONST(uint, FILTER_BOX, 0u);
CURTAIN_CONST(uint, FILTER_TENT, 1u);

struct FrameParams {
  CameraParams camera;
  uvec2 imageSize;        // pixels
  // Samples of a dispatch (trace.comp): a pixel holding n samples (its accumulated count) traces
  // indices firstSample + n up to min(sampleEnd, firstSample + n + samplesPerDispatch) - 1, so a
  // pixel whose previous dispatch was cut short catches up (COUNTER_FINISHED).
  uint firstSample;         // sample index of every pixel's first sample (a partial's FIRST)
  uint samplesPerDispatch;  // at most this many samples per pixel in this dispatch
  vec3 background;        // radiance of rays that miss
  uint maxDepth;          // ray-tree depth limit (1 = camera rays only)
  vec3 ambient;           // Whitted's ambient term, multiplied by the diffuse colour
  float minContribution;  // drop pending rays whose weight falls below this
  uint lightCount;
  uint seed;
  uint samplerKind;       // SAMPLER_*: how per-pixel shifts are made
  uint pixelFilter;       // FILTER_*
  uint tableSize;         // points per sample table
  uint hasMotion;         // 1 when the motion buffers exist (the full variant checks it)
  uint cornerRays;        // 1: one ray through each pixel corner of a (width-1)x(height-1) film (SPD)
  float pixelSpreadAngle;  // ray-cone spread of a camera ray, radians per pixel (docs/textures.md)
  uint tableOffsets[SAMPLE_DIM_COUNT];  // first entry of each table (INVALID_INDEX: not made)
  Environment environment;  // light from outside; ENV_NONE: a ray that leaves sees `background`
  uint sampleEnd;  // one past the last sample index this dispatch brings each pixel to
  // 1: a pixel whose loops were cut short stores its sums anyway (its last sample lacks what the
  // cut loops would have added; Renderer::addSamples, once one sample alone is too long).
  uint keepCutSamples;
  // Spectral transport only (docs/spectral.md, "One wavelength"): 0 samples the wavelengths;
  // otherwise every sample carries this one, in nm within [SPECTRAL_LAMBDA_MIN, MAX], and the
  // pixel holds the spectral radiance there, grey, instead of a colour.
  float fixedWavelength;
};

// Keyframed motion blur (docs/distribution.md, "Motion"; Embree's multi-segment time steps): a
// moving primitive has K segments over the shutter and keys 0..K at equally spaced times. Its
// primitive buffer entry holds key 0; its keys 1..K are K consecutive entries of the motion buffer
// from its first one, each the vertices' displacement from key 0 (displacements, not positions,
// so that moving the whole scene leaves them unchanged). At shutter fraction u the shader takes
// segment s = min(floor(u K), K - 1) and lerps keys s and s + 1. Both buffers exist only when
// something moves.
CURTAIN_CONST(uint, MOTION_MAX_SEGMENTS, 64u);
struct SphereMotion {
  vec3 offset;   // centre at this key minus the centre at key 0
  float radius;  // radius at this key
};
struct TriangleMotion {
  vec3 d0;  // v0 at this key minus v0 at key 0
  vec3 d1;
  vec3 d2;
};

// Rays traced, by kind; the trace kernel adds each invocation's counts once at its end.
CURTAIN_CONST(uint, COUNTER_CAMERA, 0u);
CURTAIN_CONST(uint, COUNTER_REFLECTED, 1u);
CURTAIN_CONST(uint, COUNTER_REFRACTED, 2u);
CURTAIN_CONST(uint, COUNTER_SHADOW, 3u);
CURTAIN_CONST(uint, COUNTER_CAMERA_HITS, 4u);
CURTAIN_CONST(uint, COUNTER_STACK_OVERFLOW, 5u);  // secondary rays lost to a full stack (never expected)
// Invocations that reached the end of their samples and stored them. The others were cut short
// and left their pixel as it was: lavapipe ends every loop of an invocation once all its loops
// together have made 65535 iterations in one dispatch (Mesa's LP_MAX_TGSI_LOOP_ITERATIONS).
// On real GPUs every pixel's invocation finishes.
CURTAIN_CONST(uint, COUNTER_FINISHED, 6u);
CURTAIN_CONST(uint, COUNTER_COUNT, 7u);  // one past the last COUNTER_*

// ---- Test-kernel ray batches ------------------------------------------------------------------
struct TestRay {
  vec3 origin;
  float tMin;
  vec3 direction;
  float tMax;
};
struct TestHit {
  float t;
  uint primRef;  // INVALID_INDEX on a miss
  float u;       // barycentrics (triangles)
  float v;
};

CURTAIN_END_SHARED
#endif
