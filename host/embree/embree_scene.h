// Embree 3 (Wald et al. 2014, "Embree: A Kernel Framework for Efficient CPU Ray Tracing") over the
// same GpuGeometry the GPU traverses: a second intersection oracle, independent of Curtain's BVH
// and of the GLSL intersection code, and the reference that tools/bench_trace measures against.
// Triangles are Embree's own (RTC_GEOMETRY_TYPE_TRIANGLE); spheres are either Embree's sphere
// points or user geometry with the oracle's double-precision test; cones are user geometry, with the
// oracle's double-precision test or a float test of Embree's precision (float_cone.h; Embree's
// cone curves are capped, not open truncated cones).
#pragma once

#include <embree3/rtcore.h>

#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/gpu_geometry.h"
#include "float_cone.h"

namespace curtain::embree {

struct SceneOptions {
  // Threads Embree's own (TBB) build may use; the tracing threads are the caller's.
  unsigned buildThreads = 2;
  // true: RTC_GEOMETRY_TYPE_SPHERE_POINT (Embree's float sphere test, fastest); false: user
  // geometry running oracle::intersectSphere in double (exact reference, slower).
  bool nativeSpheres = true;
  // true: cones through intersectFloatCone (float, the benchmark's fair counterpart of Curtain's
  // float test); false: the oracle's double-precision cone test (the agreement tests' reference).
  bool floatCones = false;
  // RTC_SCENE_FLAG_ROBUST (the tests).
  bool robust = false;
  // The scene's and the triangles' build quality (rtcSetSceneBuildQuality); HIGH adds spatial
  // splits (Embree's SBVH builder).
  RTCBuildQuality quality = RTC_BUILD_QUALITY_MEDIUM;
};

struct SceneStats {
  double buildSeconds = 0.0;  // rtcCommitScene
  // Bytes Embree holds after the build, from its memory monitor: the BVH, index buffers, copied
  // sphere points.
  int64_t memoryBytes = 0;
  // Bytes of GpuGeometry that Embree reads in place (the triangle array as its vertex buffer, and
  // the primitives that user geometry callbacks read); not in memoryBytes.
  int64_t sharedBytes = 0;
  int64_t peakMemoryBytes = 0;  // including build-time scratch
};

class Scene {
 public:
  // `geometry` must outlive the Scene: vertex buffers are shared with it, not copied.
  static Result<std::unique_ptr<Scene>> create(const GpuGeometry& geometry,
                                               const SceneOptions& options = {});
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  RTCScene handle() const { return scene_; }
  RTCDevice device() const { return device_; }
  const SceneStats& stats() const { return stats_; }
  // Curtain's primitive reference (kind << PRIM_KIND_SHIFT | index) of an Embree hit.
  uint32_t primRef(unsigned geomID, unsigned primID) const {
    return (geomKind_[geomID] << gpu::PRIM_KIND_SHIFT) | primID;
  }
  // Whether the library was built with the 16-wide packet kernels (AVX-512), and 8-wide (AVX).
  bool nativeRay16() const;
  bool nativeRay8() const;
  std::string version() const;

 private:
  Scene() = default;
  static bool onMemory(void* user, ssize_t bytes, bool post);
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<uint32_t> geomKind_;  // by geomID
  std::vector<FloatCone> floatCones_;  // the float cones' user data
  SceneStats stats_;
  int64_t liveBytes_ = 0;
};

}  // namespace curtain::embree
