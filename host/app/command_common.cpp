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
  if (!o.scene) return makeWhittedScene();
  Result<Scene> s = loadScene(*o.scene);
  if (s.ok()) {
    for (const std::string& w : s->warnings) std::fprintf(stderr, "curtain: warning: %s\n", w.c_str());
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
  if (Status st = checkImageSize(ro.width, ro.height); !st.ok()) {
    return makeError("--size", st.error().message);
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
