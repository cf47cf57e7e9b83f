#include "float_cone.h"

#include <cmath>
#include <limits>

namespace curtain::embree {

std::vector<FloatCone> prepareFloatCones(const GpuGeometry& g) {
  std::vector<FloatCone> cones;
  cones.reserve(g.cones.size());
  for (const gpu::Cone& c : g.cones) {
    const glm::vec3 a = c.apex - c.base;
    const float h = glm::length(a);
    // A cone of no height has no side: an inverted height makes every test miss.
    FloatCone f{c.base, h > 0.0f ? h : -1.0f, h > 0.0f ? a / h : glm::vec3(0, 0, 1), c.baseRadius,
                h > 0.0f ? (c.apexRadius - c.baseRadius) / h : 0.0f};
    cones.push_back(f);
  }
  return cones;
}

bool intersectFloatCone(const FloatCone& c, glm::vec3 org, glm::vec3 dir, float tnear,
                        float tfar, float& tHit, glm::vec3& normal) {
  if (!(c.height > 0.0f)) return false;
  // Along the ray from o: height z(t) = z0 + t zd over the base, offset from the axis
  // p(t) = p0 + t pd, radius r(t) = r0 + t rd; the side is |p(t)|^2 = r(t)^2, i.e.
  // a t^2 + 2 b t + c0 = 0. Two float precautions, as any float cone test needs on thin cones
  // seen from afar: an origin farther than twice the bounding sphere's radius from the cone's
  // middle first moves along the ray to its closest approach to it (tShift), so that c0 does not
  // cancel from |o|^2; and both differences of squares are factored, (x - y)(x + y).
  glm::vec3 o = org - c.base;
  const glm::vec3 fromMiddle = o - (0.5f * c.height) * c.axis;
  const float rMax = std::max(std::abs(c.baseRadius), std::abs(c.baseRadius + c.slope * c.height));
  const float bound2 = 0.25f * c.height * c.height + rMax * rMax;
  float tShift = 0.0f;
  const float dd = glm::dot(dir, dir);
  if (glm::dot(fromMiddle, fromMiddle) > 4.0f * bound2 && dd > 0.0f) {
    tShift = -glm::dot(fromMiddle, dir) / dd;
    o += tShift * dir;
  }
  const float z0 = glm::dot(o, c.axis), zd = glm::dot(dir, c.axis);
  const glm::vec3 p0 = o - z0 * c.axis, pd = dir - zd * c.axis;
  const float r0 = c.baseRadius + c.slope * z0, rd = c.slope * zd;
  const float lp = glm::length(p0), ld = glm::length(pd), ard = std::abs(rd);
  const float a = (ld - ard) * (ld + ard);
  const float b = glm::dot(p0, pd) - r0 * rd;
  const float c0 = (lp - r0) * (lp + r0);
  float roots[2];
  if (std::abs(a) < 1e-12f * dd) {
    // Parallel to a line of the surface: one root.
    if (b == 0.0f) return false;
    roots[0] = roots[1] = -c0 / (2.0f * b);
  } else {
    const float disc = b * b - a * c0;
    if (!(disc >= 0.0f)) return false;
    // Roots without cancellation (Numerical Recipes 5.6): q = -(b + sign(b) sqrt(disc)).
    const float q = -(b + std::copysign(std::sqrt(disc), b));
    const float ra = q / a, rb = q != 0.0f ? c0 / q : ra;
    roots[0] = std::min(ra, rb);
    roots[1] = std::max(ra, rb);
  }
  for (float root : roots) {
    const float t = tShift + root;
    if (!(t > tnear && t < tfar)) continue;
    const float z = z0 + root * zd;
    // Between the two disks, where the radius is >= 0: not the cone's mirrored nappe.
    if (!(z >= 0.0f && z <= c.height && c.baseRadius + c.slope * z >= 0.0f)) continue;
    tHit = t;
    const glm::vec3 radial = p0 + root * pd;
    normal = radial - c.slope * glm::length(radial) * c.axis;
    return true;
  }
  return false;
}

namespace {

const FloatCone& coneOf(void* user, unsigned primID) {
  return (*static_cast<const std::vector<FloatCone>*>(user))[primID];
}

void bounds(const RTCBoundsFunctionArguments* args) {
  const FloatCone& c = coneOf(args->geometryUserPtr, args->primID);
  // Each end disk lies within its centre +- radius * sqrt(1 - axis_i^2) on axis i.
  const glm::vec3 spread = glm::sqrt(glm::max(glm::vec3(0.0f), 1.0f - c.axis * c.axis));
  const float h = std::max(c.height, 0.0f);
  const glm::vec3 apex = c.base + h * c.axis;
  const float apexRadius = c.baseRadius + c.slope * h;
  const glm::vec3 lo = glm::min(c.base - c.baseRadius * spread, apex - apexRadius * spread);
  const glm::vec3 hi = glm::max(c.base + c.baseRadius * spread, apex + apexRadius * spread);
  // Padded by a few ulps of the extent for the float test's rounding.
  const glm::vec3 pad = 1e-5f * (glm::abs(lo) + glm::abs(hi)) + 1e-30f;
  args->bounds_o->lower_x = lo.x - pad.x;
  args->bounds_o->lower_y = lo.y - pad.y;
  args->bounds_o->lower_z = lo.z - pad.z;
  args->bounds_o->upper_x = hi.x + pad.x;
  args->bounds_o->upper_y = hi.y + pad.y;
  args->bounds_o->upper_z = hi.z + pad.z;
}

// The float test on ray i of Embree's N-wide ray block.
bool hitOf(const FloatCone& c, RTCRayN* ray, unsigned n, unsigned i, float& t, glm::vec3& ng) {
  const glm::vec3 org(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i),
                      RTCRayN_org_z(ray, n, i));
  const glm::vec3 dir(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i),
                      RTCRayN_dir_z(ray, n, i));
  return intersectFloatCone(c, org, dir, RTCRayN_tnear(ray, n, i), RTCRayN_tfar(ray, n, i), t,
                            ng);
}

void intersect(const RTCIntersectFunctionNArguments* args) {
  const FloatCone& c = coneOf(args->geometryUserPtr, args->primID);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  const unsigned n = args->N;
  for (unsigned i = 0; i < n; ++i) {
    if (!args->valid[i]) continue;
    float t;
    glm::vec3 ng;
    if (!hitOf(c, ray, n, i, t, ng)) continue;
    RTCRayN_tfar(ray, n, i) = t;
    RTCHitN_Ng_x(hit, n, i) = ng.x;
    RTCHitN_Ng_y(hit, n, i) = ng.y;
    RTCHitN_Ng_z(hit, n, i) = ng.z;
    RTCHitN_u(hit, n, i) = 0.0f;
    RTCHitN_v(hit, n, i) = 0.0f;
    RTCHitN_primID(hit, n, i) = args->primID;
    RTCHitN_geomID(hit, n, i) = args->geomID;
    RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
  }
}

void occluded(const RTCOccludedFunctionNArguments* args) {
  const FloatCone& c = coneOf(args->geometryUserPtr, args->primID);
  RTCRayN* ray = args->ray;
  const unsigned n = args->N;
  for (unsigned i = 0; i < n; ++i) {
    if (!args->valid[i]) continue;
    float t;
    glm::vec3 ng;
    if (hitOf(c, ray, n, i, t, ng)) {
      RTCRayN_tfar(ray, n, i) = -std::numeric_limits<float>::infinity();
    }
  }
}

}  // namespace

unsigned attachFloatCones(RTCDevice device, RTCScene scene, const std::vector<FloatCone>& cones) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, unsigned(cones.size()));
  rtcSetGeometryUserData(geom, const_cast<std::vector<FloatCone>*>(&cones));
  rtcSetGeometryBoundsFunction(geom, &bounds, nullptr);
  rtcSetGeometryIntersectFunction(geom, &intersect);
  rtcSetGeometryOccludedFunction(geom, &occluded);
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  return id;
}

}  // namespace curtain::embree
