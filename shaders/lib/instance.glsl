// Instances of the two-level BVH (docs/instancing.md, shared/gpu_types.h Instance): the ray mapped
// into the mesh's space, the mesh's own tree walked there, and the surface at a hit carried back
// to world space with error bounds that hold under rotation, non-uniform and negative scale.
#ifndef CURTAIN_LIB_INSTANCE_GLSL
#define CURTAIN_LIB_INSTANCE_GLSL
#include "lib/bvh_nodes.glsl"
#include "lib/triangle_hit.glsl"

// The affine map whose rows are r at point p, and its linear part at vector v. `precise`: the
// error bounds below assume each product and sum rounds once.
vec3 affinePoint(vec4 r[3], vec3 p) {
  precise vec3 q = vec3(dot(r[0].xyz, p) + r[0].w, dot(r[1].xyz, p) + r[1].w,
                        dot(r[2].xyz, p) + r[2].w);
  return q;
}
vec3 linearPart(vec4 r[3], vec3 v) {
  precise vec3 q = vec3(dot(r[0].xyz, v), dot(r[1].xyz, v), dot(r[2].xyz, v));
  return q;
}
// |M| |p| + |translation| for the rows r: what gamma(3) multiplies in the rounding bound of
// affinePoint (Pharr, Jakob & Humphreys, "Physically Based Rendering" 4th ed., sec. 6.8.4).
vec3 affineMagnitude(vec4 r[3], vec3 p) {
  vec3 a = abs(p);
  return vec3(dot(abs(r[0].xyz), a) + abs(r[0].w), dot(abs(r[1].xyz), a) + abs(r[1].w),
              dot(abs(r[2].xyz), a) + abs(r[2].w));
}
// The transpose of the rows' linear part at n: normals to world space by worldToObject's rows.
vec3 transposedLinear(vec4 r[3], vec3 n) { return n.x * r[0].xyz + n.y * r[1].xyz + n.z * r[2].xyz; }

// The mesh level: its triangles only (no instance has instances).
#define WALK_CLOSEST closestHitInMesh
#define WALK_ANY anyHitInMesh
#define WALK_TEST_CLOSEST(ref) intersectTriangleAt(org, shear, ref & PRIM_INDEX_MASK, hit.t, rt, hit)
#define WALK_TEST_ANY(ref) occludesTriangleAt(org, shear, ref & PRIM_INDEX_MASK, tMax, rt)
#include "lib/bvh_walk.glsl"

// The closest hit in instance `index` closer than tMax: on one, sets hit (instance = index) and
// returns true. The direction is mapped but not normalised, so t is the same in both spaces.
bool intersectInstance(vec3 org, vec3 dir, uint index, float tMax, RayTime rt, inout Hit hit) {
  Instance inst = instanceAt(index);
  Hit h = Hit(tMax, INVALID_INDEX, 0.0, 0.0, INVALID_INDEX);
  h = closestHitInMesh(affinePoint(inst.worldToObject, org), linearPart(inst.worldToObject, dir),
                       inst.meshRoot, h, rt);
  if (h.primRef == INVALID_INDEX) return false;
  hit = h;
  hit.instance = index;
  return true;
}

bool occludedByInstance(vec3 org, vec3 dir, uint index, float tMax, RayTime rt) {
  Instance inst = instanceAt(index);
  return anyHitInMesh(affinePoint(inst.worldToObject, org), linearPart(inst.worldToObject, dir),
                      inst.meshRoot, tMax, rt);
}

// The surface at a hit on an instance's triangle, in world space. The point is the object-space
// point (lib/triangle.glsl) mapped by objectToWorld. Its error box in world space must hold
// everything that may move it off the surface as a ray leaving it sees it: the object point's own
// error and the object-space re-test's (for any dominant axis, since the mapped ray's differs),
// plus the rounding of mapping the world origin back into object space (gamma(3) of
// |worldToObject| |p|), all carried to world space by |objectToWorld|, and the rounding of the
// forward map itself. Sidedness with respect to planes parallel to the surface survives affine
// maps, so an origin past this box along the world normal is past the object box along the
// object normal (lib/offset.glsl then moves it there).
SurfaceHit instanceSurface(Hit hit) {
  Instance inst = instanceAt(hit.instance);
  uint index = hit.primRef & PRIM_INDEX_MASK;
  Triangle tri = triangleAt(index);
  SurfaceHit s = triangleSurface(tri, hit.b1, hit.b2);
  vec3 p = affinePoint(inst.objectToWorld, s.position);
  float retest = max(s.retestError.x, max(s.retestError.y, s.retestError.z));
  vec3 objectError = s.positionError + vec3(retest) +
                     roundingGamma(3.0) * affineMagnitude(inst.worldToObject, p);
  vec3 carried = vec3(dot(abs(inst.objectToWorld[0].xyz), objectError),
                      dot(abs(inst.objectToWorld[1].xyz), objectError),
                      dot(abs(inst.objectToWorld[2].xyz), objectError));
  s.positionError = (1.0 + roundingGamma(3.0)) * carried +
                    roundingGamma(3.0) * affineMagnitude(inst.objectToWorld, s.position);
  s.retestError = vec3(0.0);
  s.position = p;
  // The world triangle's winding normal, as a flattened copy has it: a mirroring map reverses
  // the winding, so the carried normal is negated when the determinant is negative.
  vec4 w[3] = inst.worldToObject;
  float mirror = dot(w[0].xyz, cross(w[1].xyz, w[2].xyz)) < 0.0 ? -1.0 : 1.0;
  s.geometricNormal = mirror * normalize(transposedLinear(inst.worldToObject, s.geometricNormal));
  // Each vertex normal is carried as a normal and normalised before interpolation, as the
  // flattener and a rasteriser's vertex stage do (under non-uniform scale the order matters);
  // without vertex normals the shading normal is the geometric one.
  s.shadingNormal = s.geometricNormal;
  if (HAS_SHADING_NORMALS && (tri.flags & TRIANGLE_HAS_NORMALS) != 0u) {
    TriangleNormals n = triangleNormalsAt(index);
    n.n0 = normalize(transposedLinear(inst.worldToObject, n.n0));
    n.n1 = normalize(transposedLinear(inst.worldToObject, n.n1));
    n.n2 = normalize(transposedLinear(inst.worldToObject, n.n2));
    s.shadingNormal = triangleShadingNormal(n, hit.b1, hit.b2, s.geometricNormal);
  }
  return s;
}
#endif
