#include "gltf_importer.h"

#include <algorithm>
#include <array>
#include <exception>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "gltf_accessor.h"
#include "gltf_animation.h"
#include "gltf_file.h"
#include "gltf_material.h"
#include "gltf_primitive.h"
#include "gltf_textures.h"
#include "scene_validation.h"
#include "../spectral/dispersion.h"

namespace curtain {
namespace {

bool isSupportedExtension(const std::string& name) {
  return name == "KHR_lights_punctual" || name == "EXT_mesh_gpu_instancing" ||
         isSupportedGltfMaterialExtension(name) || isSupportedGltfTextureExtension(name);
}

std::string trimmed(const std::string& s) {
  size_t end = s.find_last_not_of(" \t\r\n");
  return end == std::string::npos ? std::string() : s.substr(0, end + 1);
}

// tinygltf reports several problems in one string, one per line.
void addLines(std::vector<std::string>& out, const std::string& file, const std::string& text) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    line = trimmed(line);
    if (!line.empty()) out.push_back(file + ": " + line);
  }
}

// Images are decoded to RGBA8 by decodeGltfImage; those it cannot decode are listed in `failures`.
Result<tinygltf::Model> readModel(const std::filesystem::path& path, const std::string& file,
                                  std::vector<std::string>& warnings, GltfImageFailures& failures) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return makeError(path.string(), std::filesystem::exists(path, ec) ? "not a regular file"
                                                                       : "file not found");
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) return makeError(path.string(), "cannot read file");

  CURTAIN_TRY(checkGltfBytes(bytes, file));

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(gltfFileCallbacks());
  loader.SetImageLoader(decodeGltfImage, &failures);
  tinygltf::Model model;
  std::string err, warn;
  const std::string baseDir = path.parent_path().string();
  bool ok = false;
  try {
    ok = isGlb(bytes) ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                   static_cast<unsigned int>(bytes.size()), baseDir)
                      : loader.LoadASCIIFromString(&model, &err, &warn,
                                                   reinterpret_cast<const char*>(bytes.data()),
                                                   static_cast<unsigned int>(bytes.size()), baseDir);
  } catch (const std::exception& e) {  // tinygltf throws on some malformed input it misses
    return makeError(file, std::string("malformed glTF: tinygltf failed: ") + e.what());
  }
  if (!ok) {
    std::string reason = trimmed(err);
    return makeError(file, "malformed glTF: " + (reason.empty() ? "unknown error" : reason));
  }
  addLines(warnings, file, warn);
  return model;
}

glm::dmat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major
  glm::dvec3 t(0.0), s(1.0);
  glm::dquat r(1.0, 0.0, 0.0, 0.0);
  if (node.translation.size() == 3) t = glm::make_vec3(node.translation.data());
  if (node.scale.size() == 3) s = glm::make_vec3(node.scale.data());
  // glTF stores quaternions as (x, y, z, w); glm's constructor takes w first.
  if (node.rotation.size() == 4) {
    r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
  }
  // T * R * S (spec §3.5.3 "Transformations").
  return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
}

glm::vec3 colorOf(const std::vector<double>& c) {
  if (c.size() < 3) return glm::vec3(1.0f);
  return glm::vec3(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
}

// One import of a parsed model into a scene.
class GltfImport {
 public:
  GltfImport(const tinygltf::Model& model, const GltfImageFailures& failures, Scene& scene,
             std::string file, glm::dmat4 transform)
      : model_(model), failures_(failures), scene_(scene), file_(std::move(file)),
        transform_{transform},
        meshCache_(model.meshes.size()), meshConverted_(model.meshes.size(), false),
        onPath_(model.nodes.size(), false), visited_(model.nodes.size(), false) {}

  Status run() {
    CURTAIN_TRY(checkExtensions());
    materialOffset_ = static_cast<uint32_t>(scene_.materials.size());
    // Scene::materialTextures stays parallel to the materials from here on.
    scene_.materialTextures.resize(scene_.materials.size());
    GltfTextureReader textures(model_, failures_, scene_, file_);
    for (size_t i = 0; i < model_.materials.size(); ++i) {
      const tinygltf::Material& m = model_.materials[i];
      const std::string name = m.name.empty() ? "material " + std::to_string(i) : m.name;
      scene_.materials.push_back(convertGltfMaterial(m));
      if (const gpu::MaterialDispersion d = gltfMaterialDispersion(m); spectral::isDispersive(d)) {
        scene_.dispersion.resize(scene_.materials.size());  // docs/spectral.md
        scene_.dispersion.back() = d;
      }
      scene_.materialNames.push_back(name);
      scene_.materialTextures.push_back(textures.read(m, name));
    }
    CURTAIN_TRY(prepareAnimation());
    Result<std::vector<int>> roots = rootNodes();
    if (!roots) return roots.error();
    for (int node : roots.value()) CURTAIN_TRY(visitNode(node, transform_, "scene"));
    if (skippedPrimitives_ > 0) {
      scene_.warnings.push_back(file_ + ": skipping " + std::to_string(skippedPrimitives_) +
                                " primitive(s) of points or lines (no surface to render)");
    }
    return {};
  }

  const std::optional<Camera>& camera() const { return camera_; }

 private:
  Status checkExtensions() {
    for (const std::string& e : model_.extensionsRequired) {
      if (!isSupportedExtension(e) && !isApproximatedGltfMaterialExtension(e)) {
        return makeError(file_, "extension " + e + " is required but not supported");
      }
    }
    for (const std::string& e : model_.extensionsUsed) {
      if (isApproximatedGltfMaterialExtension(e)) {
        scene_.warnings.push_back(file_ + ": " + e + " is approximated: " +
                                  gltfExtensionApproximation(e));
      } else if (!isSupportedExtension(e)) {
        scene_.warnings.push_back(file_ + ": ignoring extension " + e);
      }
    }
    return {};
  }

  // Animations are sampled at the key times of the scene camera's shutter (gltf_animation.h):
  // K + 1 of them when something animated changes over it, else the one time shutter open.
  Status prepareAnimation() {
    Result<GltfAnimation> animation = GltfAnimation::read(model_, file_, scene_.warnings);
    if (!animation) return animation.error();
    animation_ = std::move(animation.value());
    const Camera& camera = scene_.camera;
    const uint32_t segments = animation_.segmentsFor(camera.shutterOpen, camera.shutterClose);
    for (uint32_t k = 0; k <= segments; ++k) keyTimes_.push_back(motionKeyTime(camera, k, segments));
    return {};
  }

  // The node's local transform at every key time (one when it is not animated).
  std::vector<glm::dmat4> localKeys(const tinygltf::Node& node, int index) const {
    if (!animation_.animates(index)) return {localTransform(node)};
    std::vector<glm::dmat4> keys;
    for (double t : keyTimes_) keys.push_back(animation_.localAt(node, index, t).matrix());
    return keys;
  }

  // The default scene, else scene 0, else (a file with nodes but no scenes) every root node.
  Result<std::vector<int>> rootNodes() const {
    if (!model_.scenes.empty()) {
      int index = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (static_cast<size_t>(index) >= model_.scenes.size()) {
        return makeError(file_, "default scene " + std::to_string(index) + " is out of range (" +
                                    std::to_string(model_.scenes.size()) + " scenes)");
      }
      return model_.scenes[static_cast<size_t>(index)].nodes;
    }
    std::vector<bool> isChild(model_.nodes.size(), false);
    for (const tinygltf::Node& n : model_.nodes) {
      for (int c : n.children) {
        if (c >= 0 && static_cast<size_t>(c) < isChild.size()) isChild[static_cast<size_t>(c)] = true;
      }
    }
    std::vector<int> roots;
    for (size_t i = 0; i < isChild.size(); ++i) {
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
    }
    return roots;
  }

  // `parent`: the parent's world transform, one or (under an animated ancestor) one per key time.
  Status visitNode(int index, const std::vector<glm::dmat4>& parent, const std::string& referrer) {
    if (index < 0 || static_cast<size_t>(index) >= model_.nodes.size()) {
      return makeError(file_, referrer + ": node " + std::to_string(index) + " is out of range (" +
                                  std::to_string(model_.nodes.size()) + " nodes)");
    }
    const size_t i = static_cast<size_t>(index);
    // The spec requires a strict tree (§3.5.1): a cycle would recurse forever, and a node shared
    // by several parents (or listed twice) could multiply the instances exponentially.
    if (onPath_[i]) return makeError(file_, "node " + std::to_string(index) + " is its own ancestor");
    if (visited_[i]) {
      return makeError(file_, referrer + ": node " + std::to_string(index) +
                                  " is reached a second time (glTF nodes form a strict tree: one "
                                  "parent each)");
    }
    onPath_[i] = true;
    visited_[i] = true;
    const tinygltf::Node& node = model_.nodes[i];
    const std::vector<glm::dmat4> local = localKeys(node, index);
    std::vector<glm::dmat4> world(std::max(parent.size(), local.size()));
    for (size_t k = 0; k < world.size(); ++k) {
      world[k] = parent[std::min(k, parent.size() - 1)] * local[std::min(k, local.size() - 1)];
    }
    if (node.mesh >= 0) CURTAIN_TRY(addInstances(node, world));
    // Lights and the camera take the pose at shutter open: only geometry is blurred.
    CURTAIN_TRY(addLight(node, world[0]));
    CURTAIN_TRY(considerCamera(node, world[0]));
    for (int child : node.children) {
      CURTAIN_TRY(visitNode(child, world, "node " + std::to_string(index)));
    }
    onPath_[i] = false;
    return {};
  }

  uint32_t defaultMaterial() {
    if (!defaultMaterial_) {
      defaultMaterial_ = static_cast<uint32_t>(scene_.materials.size());
      scene_.materials.push_back(defaultGltfMaterial());
      scene_.materialNames.push_back("glTF default material");
      scene_.materialTextures.resize(scene_.materials.size());
    }
    return *defaultMaterial_;
  }

  // The Scene meshes of a glTF mesh (one per triangle primitive), converted on first use so that
  // nodes sharing a mesh share its Scene meshes.
  Result<std::vector<uint32_t>> meshesOf(int index) {
    const size_t m = static_cast<size_t>(index);
    if (meshConverted_[m]) return meshCache_[m];
    const tinygltf::Mesh& gm = model_.meshes[m];
    const std::string meshPlace =
        gm.name.empty() ? "mesh " + std::to_string(index)
                        : "mesh '" + gm.name + "' (" + std::to_string(index) + ")";
    std::vector<uint32_t> out;
    for (size_t p = 0; p < gm.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = gm.primitives[p];
      const std::string where = file_ + ": " + meshPlace + " primitive " + std::to_string(p);
      if (!isTriangleMode(prim.mode)) {
        if (prim.mode < TINYGLTF_MODE_POINTS || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN) {
          return makeError(where, "unknown mode " + std::to_string(prim.mode));
        }
        ++skippedPrimitives_;
        continue;
      }
      Result<Mesh> mesh = convertPrimitive(model_, prim, file_, where);
      if (!mesh) return mesh.error();
      mesh->name = gm.name.empty() ? "mesh " + std::to_string(index) : gm.name;
      if (gm.primitives.size() > 1) mesh->name += " primitive " + std::to_string(p);
      if (prim.material >= 0) {
        if (static_cast<size_t>(prim.material) >= model_.materials.size()) {
          return makeError(where, "material " + std::to_string(prim.material) +
                                      " is out of range (" +
                                      std::to_string(model_.materials.size()) + " materials)");
        }
        mesh->material = materialOffset_ + static_cast<uint32_t>(prim.material);
        checkTexCoords(scene_.materialTextures[mesh->material], mesh.value(),
                       scene_.materialNames[mesh->material], where, scene_.warnings);
      } else {
        mesh->material = defaultMaterial();
      }
      out.push_back(static_cast<uint32_t>(scene_.meshes.size()));
      scene_.meshes.push_back(std::move(mesh.value()));
    }
    meshConverted_[m] = true;
    meshCache_[m] = out;
    return out;
  }

  // EXT_mesh_gpu_instancing: per-instance TRS in the node's space, applied before the node's
  // world transform. An empty list means no instancing (one instance at the node).
  Result<std::vector<glm::dmat4>> gpuInstances(const tinygltf::Node& node, int nodeIndex) {
    auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
    if (ext == node.extensions.end() || !ext->second.Has("attributes")) {
      return std::vector<glm::dmat4>{};
    }
    const tinygltf::Value& attributes = ext->second.Get("attributes");
    const std::string where = file_ + ": node " + std::to_string(nodeIndex) + ": EXT_mesh_gpu_instancing";
    std::array<std::vector<float>, 3> trs;
    const std::array<const char*, 3> names = {"TRANSLATION", "ROTATION", "SCALE"};
    const std::array<int, 3> widths = {3, 4, 3};
    std::optional<size_t> count;
    for (size_t k = 0; k < 3; ++k) {
      if (!attributes.Has(names[k])) continue;
      const tinygltf::Value& a = attributes.Get(names[k]);
      if (!a.IsNumber()) return makeError(where, std::string(names[k]) + " is not an accessor index");
      Result<std::vector<float>> values = readAccessorFloats(model_, a.GetNumberAsInt(), widths[k], file_);
      if (!values) return values.error();
      trs[k] = std::move(values.value());
      const size_t n = trs[k].size() / static_cast<size_t>(widths[k]);
      if (count && *count != n) return makeError(where, "attributes have different counts");
      count = n;
    }
    std::vector<glm::dmat4> out(count.value_or(0));
    for (size_t i = 0; i < out.size(); ++i) {
      glm::dvec3 t(0.0), s(1.0);
      glm::dquat r(1.0, 0.0, 0.0, 0.0);
      if (!trs[0].empty()) t = glm::dvec3(trs[0][3 * i], trs[0][3 * i + 1], trs[0][3 * i + 2]);
      if (!trs[1].empty()) r = glm::dquat(trs[1][4 * i + 3], trs[1][4 * i], trs[1][4 * i + 1], trs[1][4 * i + 2]);
      if (!trs[2].empty()) s = glm::dvec3(trs[2][3 * i], trs[2][3 * i + 1], trs[2][3 * i + 2]);
      out[i] = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) *
               glm::scale(glm::dmat4(1.0), s);
    }
    return out;
  }

  Status addInstances(const tinygltf::Node& node, const std::vector<glm::dmat4>& world) {
    const int nodeIndex = static_cast<int>(&node - model_.nodes.data());
    if (static_cast<size_t>(node.mesh) >= model_.meshes.size()) {
      return makeError(file_, "node " + std::to_string(nodeIndex) + ": mesh " +
                                  std::to_string(node.mesh) + " is out of range (" +
                                  std::to_string(model_.meshes.size()) + " meshes)");
    }
    Result<std::vector<uint32_t>> meshes = meshesOf(node.mesh);
    if (!meshes) return meshes.error();
    Result<std::vector<glm::dmat4>> instances = gpuInstances(node, nodeIndex);
    if (!instances) return instances.error();
    if (instances.value().empty()) instances.value().push_back(glm::dmat4(1.0));
    for (const glm::dmat4& local : instances.value()) {
      for (uint32_t mesh : meshes.value()) {
        MeshInstance instance{mesh, glm::mat4(world[0] * local)};
        if (world.size() > 1) {
          for (const glm::dmat4& key : world) instance.motionKeys.emplace_back(key * local);
        }
        scene_.instances.push_back(std::move(instance));
      }
    }
    return {};
  }

  // KHR_lights_punctual: lights sit at the node's origin and shine down its -Z axis; intensity
  // is candela (point, spot) or lux (directional), treated as W/sr and W/m^2 (design.md §3).
  Status addLight(const tinygltf::Node& node, const glm::dmat4& world) {
    auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end() || !ext->second.Has("light")) return {};
    const int index = ext->second.Get("light").GetNumberAsInt();
    if (index < 0 || static_cast<size_t>(index) >= model_.lights.size()) {
      return makeError(file_, "KHR_lights_punctual: light " + std::to_string(index) +
                                  " is out of range (" + std::to_string(model_.lights.size()) +
                                  " lights)");
    }
    const tinygltf::Light& l = model_.lights[static_cast<size_t>(index)];
    const glm::vec3 position(world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::vec3 direction(glm::normalize(glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0)));
    const glm::vec3 intensity = colorOf(l.color) * static_cast<float>(l.intensity);
    // `range` is a culling hint that the spec lets renderers ignore; falloff stays 1/d^2.
    if (l.type == "point") {
      scene_.lights.push_back(makePointLight(position, intensity, true));
    } else if (l.type == "spot") {
      scene_.lights.push_back(makeSpotLight(position, direction, intensity,
                                            static_cast<float>(l.spot.innerConeAngle),
                                            static_cast<float>(l.spot.outerConeAngle)));
    } else if (l.type == "directional") {
      scene_.lights.push_back(makeDirectionalLight(direction, intensity));
    } else {
      scene_.warnings.push_back(file_ + ": ignoring light " + std::to_string(index) +
                                " of unknown type '" + l.type + "'");
    }
    return {};
  }

  // The first perspective camera: at the node's origin, looking down -Z with +Y up (§3.10.1).
  Status considerCamera(const tinygltf::Node& node, const glm::dmat4& world) {
    if (node.camera < 0 || camera_) return {};
    if (static_cast<size_t>(node.camera) >= model_.cameras.size()) {
      return makeError(file_, "camera " + std::to_string(node.camera) + " is out of range (" +
                                  std::to_string(model_.cameras.size()) + " cameras)");
    }
    const tinygltf::Camera& c = model_.cameras[static_cast<size_t>(node.camera)];
    if (c.type != "perspective") return {};
    Camera cam;
    cam.position = glm::vec3(world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::dvec3 forward = glm::normalize(glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0));
    cam.target = cam.position + glm::vec3(forward);
    cam.up = glm::vec3(glm::normalize(glm::dmat3(world) * glm::dvec3(0.0, 1.0, 0.0)));
    // The image aspect comes from the render settings, not the file's aspectRatio.
    cam.verticalFovRadians = static_cast<float>(c.perspective.yfov);
    camera_ = cam;
    return {};
  }

  const tinygltf::Model& model_;
  const GltfImageFailures& failures_;
  Scene& scene_;
  std::string file_;
  std::vector<glm::dmat4> transform_;  // one: the including scene's transform
  GltfAnimation animation_;
  std::vector<double> keyTimes_;
  uint32_t materialOffset_ = 0;
  std::optional<uint32_t> defaultMaterial_;
  std::vector<std::vector<uint32_t>> meshCache_;
  std::vector<bool> meshConverted_;
  std::vector<bool> onPath_;
  std::vector<bool> visited_;
  size_t skippedPrimitives_ = 0;
  std::optional<Camera> camera_;
};

size_t orthographicCameras(const tinygltf::Model& model) {
  return static_cast<size_t>(std::count_if(model.cameras.begin(), model.cameras.end(),
                                           [](const tinygltf::Camera& c) { return c.type == "orthographic"; }));
}

}  // namespace

Result<Scene> loadGltf(const std::filesystem::path& path, std::optional<double> time) {
  Scene scene;
  if (time) scene.camera.shutterOpen = scene.camera.shutterClose = float(*time);
  scene.settings.tonemap = gpu::TONEMAP_PBR_NEUTRAL;  // the glTF Sample Viewer's default
  scene.settings.skyByDefault = true;                  // scene.h says why
  scene.source = path.string();
  const std::string file = sourceDisplayName(scene.source);
  GltfImageFailures failures;
  Result<tinygltf::Model> model = readModel(path, file, scene.warnings, failures);
  if (!model) return model.error();
  GltfImport import(model.value(), failures, scene, file, glm::dmat4(1.0));
  CURTAIN_TRY(import.run());
  // Before framing walks every instance's vertices (validateScene checks it again).
  CURTAIN_TRY(checkFlattenedSize(scene, hostMemoryLimitBytes()));
  if (size_t n = orthographicCameras(model.value()); n > 0) {
    scene.warnings.push_back(file + ": ignoring " + std::to_string(n) +
                             " orthographic camera(s) (only perspective cameras are supported)");
  }
  if (import.camera()) {
    scene.camera = *import.camera();
    scene.hasCamera = true;
  } else {
    frameSceneBounds(scene);
    scene.hasCamera = false;  // the framing is ours, not the file's
  }
  CURTAIN_TRY(validateScene(scene));
  return scene;
}

Status appendGltf(Scene& scene, const std::filesystem::path& path, const glm::mat4& transform) {
  const std::string file = sourceDisplayName(path.string());
  GltfImageFailures failures;
  Result<tinygltf::Model> model = readModel(path, file, scene.warnings, failures);
  if (!model) return model.error();
  GltfImport import(model.value(), failures, scene, file, glm::dmat4(transform));
  CURTAIN_TRY(import.run());
  return checkFlattenedSize(scene, hostMemoryLimitBytes());
}

}  // namespace curtain
