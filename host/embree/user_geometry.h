// Embree user geometry for the primitives Embree lacks or computes differently: open truncated
// cones (NFF "c") and, optionally, analytic spheres, each intersected with the oracle's
// double-precision test (host/oracle/intersect.h) so the reference stays independent of the GLSL.
#pragma once

#include <embree3/rtcore.h>

#include "core/gpu_geometry.h"

namespace curtain::embree {

// Attaches the cones of `geometry` (which must outlive the scene) as one user geometry; returns
// its geomID.
unsigned attachCones(RTCDevice device, RTCScene scene, const GpuGeometry& geometry);
// The same for its spheres.
unsigned attachUserSpheres(RTCDevice device, RTCScene scene, const GpuGeometry& geometry);

}  // namespace curtain::embree
