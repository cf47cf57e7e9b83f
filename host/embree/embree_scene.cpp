#include "embree_scene.h"

#include <chrono>
#include <cstdio>

#include "user_geometry.h"

namespace curtain::embree {

namespace {

void onError(void*, RTCError code, const char* message) {
  std::fprintf(stderr, "[embree] error %d: %s\n", int(code), message ? message : "");
}

}  // namespace

bool Scene::onMemory(void* user, ssize_t bytes, bool) {
  auto* self = static_cast<Scene*>(user);
  self->liveBytes_ += bytes;
  self->stats_.peakMemoryBytes = std::max(self->stats_.peakMemoryBytes, self->liveBytes_);
  return true;
}

Result<std::unique_ptr<Scene>> Scene::create(const GpuGeometry& g, const SceneOptions& options) {
  std::unique_ptr<Scene> s(new Scene());
  const std::string config = "threads=" + std::to_string(options.buildThreads);
  s->device_ = rtcNewDevice(config.c_str());
  if (!s->device_) {
    return Error{"Embree: rtcNewDevice failed (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")"};
  }
  rtcSetDeviceErrorFunction(s->device_, onError, nullptr);
  rtcSetDeviceMemoryMonitorFunction(s->device_, &Scene::onMemory, s.get());
  s->scene_ = rtcNewScene(s->device_);
  // Robust mode: traversal that never culls a box the ray grazes, the counterpart of Curtain's
  // padded slab test (Ize 2013). Off by default, as in Embree, whose speed the benchmark reports.
  if (options.robust) rtcSetSceneFlags(s->scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(s->scene_, options.quality);

  if (!g.triangles.empty()) {
    // gpu::Triangle holds v0, v1, v2 at 16-byte strides (each followed by a 4-byte field), so the
    // triangle buffer itself is Embree's vertex buffer: vertex 3i + k is vertex k of triangle i.
    RTCGeometry geom = rtcNewGeometry(s->device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geom, options.quality);
    const size_t n = g.triangles.size();
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, g.triangles.data(),
                               0, 16, 3 * n);
    auto* index = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), n));
    for (size_t i = 0; i < 3 * n; ++i) index[i] = uint32_t(i);
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(s->scene_, geom);
    rtcReleaseGeometry(geom);
    s->geomKind_.resize(id + 1);
    s->geomKind_[id] = gpu::PRIM_TRIANGLE;
    s->stats_.sharedBytes += n * sizeof(gpu::Triangle);
  }
  if (!g.spheres.empty()) {
    unsigned id;
    if (options.nativeSpheres) {
      // Embree loads points with aligned 16-byte loads, so the 24-byte gpu::Sphere records cannot
      // be shared: (x, y, z, r) are copied into a buffer of Embree's own.
      RTCGeometry geom = rtcNewGeometry(s->device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* points = static_cast<glm::vec4*>(rtcSetNewGeometryBuffer(
          geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, sizeof(glm::vec4), g.spheres.size()));
      for (size_t i = 0; i < g.spheres.size(); ++i) {
        points[i] = glm::vec4(g.spheres[i].center, g.spheres[i].radius);
      }
      rtcCommitGeometry(geom);
      id = rtcAttachGeometry(s->scene_, geom);
      rtcReleaseGeometry(geom);
    } else {
      id = attachUserSpheres(s->device_, s->scene_, g);
      s->stats_.sharedBytes += g.spheres.size() * sizeof(gpu::Sphere);
    }
    s->geomKind_.resize(std::max<size_t>(s->geomKind_.size(), id + 1));
    s->geomKind_[id] = gpu::PRIM_SPHERE;
  }
  if (!g.cones.empty()) {
    unsigned id;
    if (options.floatCones) {
      s->floatCones_ = prepareFloatCones(g);
      id = attachFloatCones(s->device_, s->scene_, s->floatCones_);
    } else {
      id = attachCones(s->device_, s->scene_, g);
    }
    s->geomKind_.resize(std::max<size_t>(s->geomKind_.size(), id + 1));
    s->geomKind_[id] = gpu::PRIM_CONE;
    // The callbacks' data: GpuGeometry's cones, or the prepared float cones.
    s->stats_.sharedBytes += options.floatCones ? s->floatCones_.size() * sizeof(FloatCone)
                                                : g.cones.size() * sizeof(gpu::Cone);
  }
  const auto start = std::chrono::steady_clock::now();
  rtcCommitScene(s->scene_);
  s->stats_.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s->stats_.memoryBytes = s->liveBytes_;
  if (RTCError e = rtcGetDeviceError(s->device_); e != RTC_ERROR_NONE) {
    return Error{"Embree: building the scene failed (error " + std::to_string(int(e)) + ")"};
  }
  return s;
}

Scene::~Scene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

bool Scene::nativeRay16() const {
  return rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0;
}
bool Scene::nativeRay8() const {
  return rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
}

std::string Scene::version() const {
  return std::to_string(rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_VERSION_MAJOR)) + "." +
         std::to_string(rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_VERSION_MINOR)) + "." +
         std::to_string(rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_VERSION_PATCH));
}

}  // namespace curtain::embree
