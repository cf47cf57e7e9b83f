// Pins every shared struct's size and field offsets: the GLSL side uses the scalar block layout,
// so these must equal the tightly packed C layout. A failure here means shaders/shared changed
// without the other side agreeing.
#include <cstddef>

#include "../../shaders/shared/bindings.h"
#include "../../shaders/shared/config.h"
#include "../../shaders/shared/gpu_types.h"

namespace curtain::gpu {

static_assert(sizeof(vec3) == 12 && alignof(vec3) == 4, "glm::vec3 must be 12 bytes, 4-aligned");

static_assert(sizeof(WideBvhNode) == WIDE_NODE_TEXELS * sizeof(uvec4));
static_assert(offsetof(WideBvhNode, minY) == 16 && offsetof(WideBvhNode, maxX) == 48);
static_assert(offsetof(WideBvhNode, children) == 96);
static_assert(WIDE_NODE_CHILDREN == sizeof(uvec4) / sizeof(uint));

// The texel strides lib/scene_buffers.glsl fetches with (RGBA32UI 16 bytes, RG32UI 8 bytes).
static_assert(sizeof(Triangle) == TRIANGLE_TEXELS * 16);
static_assert(sizeof(Sphere) == SPHERE_TEXELS * 8);
static_assert(sizeof(Cone) == CONE_TEXELS * 8);
static_assert(sizeof(Instance) == INSTANCE_TEXELS * 16);
static_assert(offsetof(Instance, objectToWorld) == 48 && offsetof(Instance, meshRoot) == 96);
// Instances share the primitive-reference scheme: the kind must fit its bits.
static_assert(PRIM_INSTANCE <= (0xFFFFFFFFu >> PRIM_KIND_SHIFT));

static_assert(sizeof(Triangle) == 48);
static_assert(offsetof(Triangle, material) == 12);
static_assert(offsetof(Triangle, v1) == 16);
static_assert(offsetof(Triangle, flags) == 28);
static_assert(offsetof(Triangle, v2) == 32);

static_assert(sizeof(TriangleNormals) == 48);
static_assert(sizeof(TriangleNormals) == TRIANGLE_NORMALS_TEXELS * 16);
static_assert(offsetof(TriangleNormals, n1) == 16 && offsetof(TriangleNormals, n2) == 32);
static_assert(sizeof(Sphere) == 24);
static_assert(offsetof(Sphere, radius) == 12);
static_assert(offsetof(Sphere, material) == 16);
static_assert(sizeof(Cone) == 40);
static_assert(offsetof(Cone, apex) == 16);
static_assert(offsetof(Cone, material) == 32);

static_assert(sizeof(Material) == 96);
static_assert(offsetof(Material, phongExponent) == 12);
static_assert(offsetof(Material, ior) == 28);
static_assert(offsetof(Material, roughness) == 44);
static_assert(offsetof(Material, flags) == 60);
static_assert(offsetof(Material, absorption) == 64);
static_assert(offsetof(Material, emission) == 80);

static_assert(sizeof(Light) == 80);
static_assert(offsetof(Light, type) == 12);
static_assert(offsetof(Light, flags) == 28);
static_assert(offsetof(Light, spotCosInner) == 44);
static_assert(offsetof(Light, spotCosOuter) == 60);
static_assert(offsetof(Light, radius) == 76);

static_assert(sizeof(CameraParams) == 80);
static_assert(offsetof(CameraParams, focusDistance) == 64);
static_assert(offsetof(CameraParams, fisheyeFov) == 76);
static_assert(sizeof(FrameParams) == 252);
static_assert(offsetof(FrameParams, sampleEnd) == 240);
static_assert(offsetof(FrameParams, fixedWavelength) == 248);
static_assert(offsetof(FrameParams, environment) == 208);
static_assert(offsetof(FrameParams, pixelSpreadAngle) == 156);
static_assert(offsetof(FrameParams, tableOffsets) == 160);
static_assert(sizeof(SphereMotion) == 16);
static_assert(offsetof(SphereMotion, radius) == 12);
static_assert(offsetof(Triangle, motionFirstKey) == 44);
static_assert(offsetof(Sphere, motion) == 20);
static_assert(MOTION_MAX_SEGMENTS <= 0xFFu, "K fits the 8 bits at SPHERE_MOTION_SHIFT");
static_assert(sizeof(TriangleMotion) == 36);
static_assert(offsetof(FrameParams, imageSize) == 80);
static_assert(offsetof(FrameParams, background) == 96);
static_assert(offsetof(FrameParams, maxDepth) == 108);
static_assert(offsetof(FrameParams, minContribution) == 124);
static_assert(offsetof(FrameParams, lightCount) == 128);

static_assert(sizeof(TestRay) == 32);
static_assert(sizeof(TestHit) == 16);

static_assert(sizeof(Heightfield) == 136);
static_assert(offsetof(Heightfield, width) == 12);
static_assert(offsetof(Heightfield, height) == 28);
static_assert(offsetof(Heightfield, heightOffset) == 44);
static_assert(offsetof(Heightfield, cellSize) == 48);
static_assert(offsetof(Heightfield, levels) == 56);
static_assert(offsetof(Heightfield, material) == 60);
static_assert(offsetof(Heightfield, flags) == 64);
static_assert(offsetof(Heightfield, levelOffset) == 72);

static_assert(BVH_MAX_DEPTH < BVH_STACK_SIZE, "a tree of depth D needs D stack entries");

// The counter buffer holds exactly the COUNTER_* slots (the kernel's per-invocation array too).
static_assert(COUNTER_COUNT == COUNTER_FINISHED + 1, "COUNTER_COUNT is the number of counters");

}  // namespace curtain::gpu
