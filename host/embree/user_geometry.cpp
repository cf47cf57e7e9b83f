#include "user_geometry.h"

#include <cmath>
#include <limits>
#include <optional>

#include "core/primitives/primitive_kind.h"
#include "oracle/intersect.h"

namespace curtain::embree {

namespace {

// What a user primitive needs: its bounds, its double-precision hit distance and normal.
struct ConeShape {
  static std::optional<double> hit(const gpu::Cone& c, const oracle::Ray& r, double tMin,
                                   double tMax) {
    return oracle::intersectCone(r, glm::dvec3(c.base), c.baseRadius, glm::dvec3(c.apex),
                                 c.apexRadius, tMin, tMax);
  }
  static glm::dvec3 normal(const gpu::Cone& c, glm::dvec3 p) {
    return oracle::coneNormal(p, glm::dvec3(c.base), c.baseRadius, glm::dvec3(c.apex),
                              c.apexRadius);
  }
  static const std::vector<gpu::Cone>& prims(const GpuGeometry& g) { return g.cones; }
  static const PrimitiveKindOps& ops() { return conePrimitive(); }
};

struct SphereShape {
  static std::optional<double> hit(const gpu::Sphere& s, const oracle::Ray& r, double tMin,
                                   double tMax) {
    return oracle::intersectSphere(r, glm::dvec3(s.center), s.radius, tMin, tMax);
  }
  static glm::dvec3 normal(const gpu::Sphere& s, glm::dvec3 p) {
    return glm::normalize(p - glm::dvec3(s.center));
  }
  static const std::vector<gpu::Sphere>& prims(const GpuGeometry& g) { return g.spheres; }
  static const PrimitiveKindOps& ops() { return spherePrimitive(); }
};

// The callbacks; the geometry's user pointer is the GpuGeometry that holds the primitives.
template <typename Shape, typename Prim>
struct UserGeometry {
  static const GpuGeometry& geometryOf(void* user) {
    return *static_cast<const GpuGeometry*>(user);
  }
  static const Prim& primOf(void* user, unsigned primID) {
    return Shape::prims(geometryOf(user))[primID];
  }

  static void bounds(const RTCBoundsFunctionArguments* args) {
    // The same conservative boxes as Curtain's builder (host/core/primitives/).
    Bounds3 b = Shape::ops().bounds(geometryOf(args->geometryUserPtr), args->primID);
    args->bounds_o->lower_x = b.min.x;
    args->bounds_o->lower_y = b.min.y;
    args->bounds_o->lower_z = b.min.z;
    args->bounds_o->upper_x = b.max.x;
    args->bounds_o->upper_y = b.max.y;
    args->bounds_o->upper_z = b.max.z;
  }

  // The oracle's rays have unit directions; t is rescaled for Embree's unnormalised direction.
  static std::optional<double> hitOf(const Prim& p, glm::dvec3 org, glm::dvec3 dir, float tnear,
                                     float tfar, double& scale) {
    double len = glm::length(dir);
    if (!(len > 0.0)) return std::nullopt;
    scale = len;
    oracle::Ray r{org, dir / len};
    return Shape::hit(p, r, double(tnear) * len, double(tfar) * len);
  }

  static void intersect(const RTCIntersectFunctionNArguments* args) {
    const Prim& prim = primOf(args->geometryUserPtr, args->primID);
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
      if (!args->valid[i]) continue;
      glm::dvec3 org(RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i),
                     RTCRayN_org_z(ray, args->N, i));
      glm::dvec3 dir(RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i),
                     RTCRayN_dir_z(ray, args->N, i));
      double scale = 1.0;
      std::optional<double> t = hitOf(prim, org, dir, RTCRayN_tnear(ray, args->N, i),
                                      RTCRayN_tfar(ray, args->N, i), scale);
      if (!t) continue;
      const float tf = float(*t / scale);
      if (!(tf < RTCRayN_tfar(ray, args->N, i))) continue;  // rounding to float can reach tfar
      glm::dvec3 n = Shape::normal(prim, org + *t * (dir / scale));
      RTCRayN_tfar(ray, args->N, i) = tf;
      RTCHitN_Ng_x(hit, args->N, i) = float(n.x);
      RTCHitN_Ng_y(hit, args->N, i) = float(n.y);
      RTCHitN_Ng_z(hit, args->N, i) = float(n.z);
      RTCHitN_u(hit, args->N, i) = 0.0f;
      RTCHitN_v(hit, args->N, i) = 0.0f;
      RTCHitN_primID(hit, args->N, i) = args->primID;
      RTCHitN_geomID(hit, args->N, i) = args->geomID;
      RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }
  }

  static void occluded(const RTCOccludedFunctionNArguments* args) {
    const Prim& prim = primOf(args->geometryUserPtr, args->primID);
    for (unsigned i = 0; i < args->N; ++i) {
      if (!args->valid[i]) continue;
      RTCRayN* ray = args->ray;
      glm::dvec3 org(RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i),
                     RTCRayN_org_z(ray, args->N, i));
      glm::dvec3 dir(RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i),
                     RTCRayN_dir_z(ray, args->N, i));
      double scale = 1.0;
      if (hitOf(prim, org, dir, RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i),
                scale)) {
        RTCRayN_tfar(ray, args->N, i) = -std::numeric_limits<float>::infinity();
      }
    }
  }
};

template <typename Shape, typename Prim>
unsigned attach(RTCDevice device, RTCScene scene, const GpuGeometry& g) {
  using G = UserGeometry<Shape, Prim>;
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, unsigned(Shape::prims(g).size()));
  rtcSetGeometryUserData(geom, const_cast<GpuGeometry*>(&g));
  rtcSetGeometryBoundsFunction(geom, &G::bounds, nullptr);
  rtcSetGeometryIntersectFunction(geom, &G::intersect);
  rtcSetGeometryOccludedFunction(geom, &G::occluded);
  rtcCommitGeometry(geom);
  unsigned id = rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  return id;
}

}  // namespace

unsigned attachCones(RTCDevice device, RTCScene scene, const GpuGeometry& geometry) {
  return attach<ConeShape, gpu::Cone>(device, scene, geometry);
}

unsigned attachUserSpheres(RTCDevice device, RTCScene scene, const GpuGeometry& geometry) {
  return attach<SphereShape, gpu::Sphere>(device, scene, geometry);
}

}  // namespace curtain::embree
