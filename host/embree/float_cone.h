// Open truncated cones (NFF "c") as Embree user geometry intersected in float, the precision
// Embree's own primitives use: the fair counterpart of Curtain's float cone test in the traversal
// benchmark (tools/bench_trace). Embree 3's RTC_GEOMETRY_TYPE_CONE_LINEAR_CURVE is a capped cone
// (rtcNewGeometry(3): "capped cone curve geometry"), not this open surface, so it is not used. The
// oracle's double-precision cones (user_geometry.h) stay the reference for the agreement tests.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "core/gpu_geometry.h"

namespace curtain::embree {

// A cone prepared for the float test: unit axis w from the base, height, base radius, and the
// slope dr/dh of the radius along the axis.
struct FloatCone {
  glm::vec3 base;
  float height;
  glm::vec3 axis;
  float baseRadius;
  float slope;
};

std::vector<FloatCone> prepareFloatCones(const GpuGeometry& geometry);

// The nearest t in (tnear, tfar) where org + t dir meets the side of `cone` between its two disks,
// with the unnormalised outward normal there; false on a miss. dir need not be unit length.
bool intersectFloatCone(const FloatCone& cone, glm::vec3 org, glm::vec3 dir, float tnear,
                        float tfar, float& t, glm::vec3& normal);

// Attaches `cones` (which must outlive the scene) as one user geometry; returns its geomID.
unsigned attachFloatCones(RTCDevice device, RTCScene scene, const std::vector<FloatCone>& cones);

}  // namespace curtain::embree
