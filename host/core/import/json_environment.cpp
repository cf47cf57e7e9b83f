#include "json_environment.h"

#include <memory>

#include <glm/gtc/constants.hpp>

#include "../environment/environment_map.h"

namespace curtain {

Result<EnvironmentDesc> parseJsonEnvironment(const JsonNode& node,
                                             const std::filesystem::path& baseDir) {
  CURTAIN_TRY(checkKeys(node, {"kind", "radiance", "intensity", "rotation", "file", "visibleToCamera"}));
  std::string kind;
  CURTAIN_TRY(readRequiredKey(node, "kind", kind, [](const JsonNode& n) {
    return readChoice(n, {"constant", "map"});
  }));
  const bool map = kind == "map";
  for (const char* key : {"rotation", "file"}) {
    if (!map && node.has(key)) {
      return node.child(key).error("only a \"map\" environment takes \"" + std::string(key) +
                                   "\"");
    }
  }
  if (map && node.has("radiance")) {
    return node.child("radiance").error(
        "a \"map\" environment takes no \"radiance\" (its texels are the radiance; scale them "
        "with \"intensity\")");
  }
  EnvironmentDesc env;
  env.kind = map ? gpu::ENV_MAP : gpu::ENV_CONSTANT;
  glm::vec3 radiance(1.0f);
  CURTAIN_TRY(readOptionalKey(node, "radiance", radiance, readColor));
  float intensity = 1.0f;
  CURTAIN_TRY(readOptionalKey(node, "intensity", intensity, readNonNegative));
  env.radiance = radiance * intensity;
  float degrees = 0.0f;
  CURTAIN_TRY(readOptionalKey(node, "rotation", degrees, readNumber));
  env.rotationRadians = degrees * (glm::pi<float>() / 180.0f);
  bool visible = true;
  CURTAIN_TRY(readOptionalKey(node, "visibleToCamera", visible, readBool));
  env.hiddenFromCamera = !visible;
  if (map) {
    std::string file;
    CURTAIN_TRY(readRequiredKey(node, "file", file, readString));
    const std::filesystem::path path = baseDir / file;
    Result<EnvironmentMap> loaded = loadEnvironmentMap(path.string());
    if (!loaded) return node.child("file").error(loaded.error().message);
    env.source = path.string();
    env.map = std::make_shared<const EnvironmentMap>(std::move(loaded.value()));
  }
  return env;
}

}  // namespace curtain
