#include "app/command_common.h"

#include <cstdio>

#include "core/default_scene.h"
#include "core/scene_loader.h"

namespace curtain {

int fail(const Error& e) {
  std::fprintf(stderr, "curtain: error: %s\n", e.message.c_str());
  return 1;
}

Result<Scene> loadCommandScene(const CliOptions& o) {
  SceneLoadOptions load;
  load.time = requestedTime(o);
  Result<Scene> s = o.scene ? loadScene(*o.scene, load) : Result<Scene>(makeWhittedScene());
  if (!s.ok()) return s;
  if (load.time) s->camera.shutterOpen = s->camera.shutterClose = float(*load.time);
  for (const std::string& w : s->warnings) std::fprintf(stderr, "curtain: warning: %s\n", w.c_str());
  Scene& scene = s.value();
  // What the importer reads but the kernel does not use yet: said once rather than rendered
  // without a word (docs/textures.md, "Alpha": MASK is honoured, BLEND not yet).
  size_t blendMaterials = 0;
  for (const MaterialTextures& mt : scene.materialTextures) {
    blendMaterials += mt.alphaMode == gpu::ALPHA_MODE_BLEND;
  }
  if (blendMaterials > 0) {
    std::fprintf(stderr,
                 "curtain: warning: %s: alphaMode BLEND of %zu material(s) is not supported: "
                 "rendered opaque\n",
                 scene.source.c_str(), blendMaterials);
  }
  EnvironmentDesc& env = scene.environment;
  const bool unlit = hasNoLight(scene);
  if (o.environment && *o.environment == "none") {
    env = EnvironmentDesc{};
  } else if (o.environment) {
    Result<EnvironmentMap> map = loadEnvironmentMap(*o.environment);
    if (!map.ok()) return makeError("--env", map.error().message);
    env = EnvironmentDesc{};
    env.kind = gpu::ENV_MAP;
    env.source = *o.environment;
    env.map = std::make_shared<const EnvironmentMap>(std::move(map.value()));
  } else if (applyDefaultEnvironment(scene)) {
    if (!o.quiet) {
      std::fprintf(stderr,
                   "curtain: note: %s is lit by a uniform white sky of radiance 1%s, not seen by "
                   "the camera (--env FILE to choose another, --env none to turn it off)\n",
                   scene.source.c_str(),
                   unlit ? ", having no lights" : " as well as its own lights");
    }
  }
  if (o.environmentIntensity) env.radiance = glm::vec3(float(*o.environmentIntensity));
  if (o.environmentRotationDegrees) {
    env.rotationRadians = float(glm::radians(*o.environmentRotationDegrees));
  }
  return s;
}

Result<RenderOptions> renderOptionsFor(const CliOptions& o, const Scene& scene) {
  RenderOptions ro;
  ro.width = o.width.value_or(scene.settings.width);
  ro.height = o.height.value_or(scene.settings.height);
  ro.maxDepth = o.maxDepth.value_or(scene.settings.maxDepth);
  ro.seed = o.seed.value_or(scene.settings.seed);
  ro.minContribution = scene.settings.minContribution;
  ro.sampler = o.sampler.value_or(ro.sampler);
  ro.pixelFilter = o.pixelFilter.value_or(ro.pixelFilter);
  ro.exposureEv = float(o.exposureEv.value_or(scene.settings.exposureEv));
  ro.tonemap = o.tonemap.value_or(scene.settings.tonemap);
  if (Status st = checkImageSize(ro.width, ro.height); !st.ok()) {
    return makeError("--size", st.error().message);
  }
  ro.fixedWavelengthNm = float(o.wavelengthNm.value_or(0.0));
  if (Status st = checkFixedWavelength(scene, ro); !st.ok()) {
    return makeError("--wavelength", st.error().message);
  }
  return ro;
}

vk::ContextOptions deviceOptions(const CliOptions& o) {
  vk::ContextOptions co;
  co.device = o.device;
  co.validation = o.validation;
  return co;
}

int validationStatus(uint64_t messages) {
  if (messages == 0) return 0;
  return fail(Error{std::to_string(messages) + " Vulkan validation messages (see above)"});
}

}  // namespace curtain
