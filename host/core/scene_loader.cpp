#include "scene_loader.h"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "camera_basis.h"
#include "emissive_lights.h"
#include "import/gltf_importer.h"
#include "import/json_scene.h"
#include "import/nff_importer.h"
#include "import/obj_importer.h"

namespace curtain {

namespace {

Result<Scene> loadByExtension(const std::filesystem::path& path, std::optional<double> time) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(path.string(), "no such file");
  if (std::filesystem::is_directory(path, ec)) {
    return makeError(path.string(), "is a folder, not a scene file");
  }
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".gltf" || ext == ".glb") return loadGltf(path, time);
  if (ext == ".json") return loadJsonScene(path, time);
  if (ext == ".nff") return loadNff(path);
  if (ext == ".obj") return loadObj(path);
  return makeError(path.string(),
                   "unknown scene format '" + ext + "' (expected .gltf, .glb, .json, .nff or .obj)");
}

}  // namespace

Result<Scene> loadScene(const std::filesystem::path& path, const SceneLoadOptions& options) {
  Result<Scene> scene = loadByExtension(path, options.time);
  if (!scene.ok()) return scene;
  // The importers sampled motion at the instant; the camera they chose keeps it too.
  if (options.time) scene->camera.shutterOpen = scene->camera.shutterClose = float(*options.time);
  CURTAIN_TRY(validateCameraBasis(scene->camera, path.string()));
  appendEmissiveTriangleLights(scene.value());
  return scene;
}

}  // namespace curtain
