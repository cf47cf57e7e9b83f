#include "json_scene.h"

#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "gltf_importer.h"
#include "json_document.h"
#include "json_environment.h"
#include "../spectral/dispersion.h"
#include "json_dispersion.h"
#include "json_fields.h"
#include "json_heightfield.h"
#include "json_media.h"
#include "json_motion.h"
#include "json_scene_parts.h"
#include "scene_validation.h"

namespace curtain {
namespace {

// The document level: top-level keys, material references, geometry and glTF includes.
class JsonSceneParser {
 public:
  JsonSceneParser(Scene& scene, const std::string& file, const std::filesystem::path& baseDir,
                  std::optional<double> time)
      : scene_(scene), file_(file), baseDir_(baseDir), time_(time) {}

  Status parse(const Json& document) {
    JsonNode root{document, "", file_};
    CURTAIN_TRY(checkKeys(root, {"camera", "settings", "background", "ambient", "materials",
                                 "lights", "spheres", "cones", "meshes", "instances", "gltf",
                                 "heightfields", "environment", "medium"}));
    if (root.has("settings")) {
      Result<RenderSettings> s = parseJsonSettings(root.child("settings"), scene_.settings);
      if (!s) return s.error();
      scene_.settings = s.value();
    }
    if (root.has("background")) CURTAIN_TRY(readInto(root.child("background"), scene_.background));
    if (root.has("ambient")) CURTAIN_TRY(readInto(root.child("ambient"), scene_.ambient));
    if (root.has("environment")) {
      Result<EnvironmentDesc> env = parseJsonEnvironment(root.child("environment"), baseDir_);
      if (!env) return env.error();
      scene_.environment = env.value();
    }
    if (root.has("medium")) {
      Result<gpu::Medium> medium = parseJsonGlobalMedium(root.child("medium"));
      if (!medium) return medium.error();
      scene_.media.global = medium.value();
    }
    // The camera before the geometry: motion is sampled over its shutter.
    if (root.has("camera")) {
      Result<Camera> camera = parseJsonCamera(root.child("camera"));
      if (!camera) return camera.error();
      scene_.camera = camera.value();
      scene_.hasCamera = true;
    }
    if (time_) scene_.camera.shutterOpen = scene_.camera.shutterClose = float(*time_);
    // Materials first: geometry refers to them by name.
    if (root.has("materials")) CURTAIN_TRY(parseMaterials(root.child("materials")));
    CURTAIN_TRY(forEach(root, "lights", [&](const JsonNode& n) -> Status {
      Result<JsonLight> light = parseJsonLight(n);
      if (!light) return light.error();
      scene_.lights.push_back(light.value().light);
      if (light.value().visible) appendLightSurface(scene_, light.value().light, "light " + n.pointer);
      return {};
    }));
    CURTAIN_TRY(forEach(root, "spheres", [&](const JsonNode& n) { return parseSphere(n); }));
    CURTAIN_TRY(forEach(root, "cones", [&](const JsonNode& n) { return parseCone(n); }));
    CURTAIN_TRY(forEach(root, "meshes", [&](const JsonNode& n) { return parseMesh(n); }));
    CURTAIN_TRY(forEach(root, "instances", [&](const JsonNode& n) { return parseInstance(n); }));
    CURTAIN_TRY(forEach(root, "gltf", [&](const JsonNode& n) { return parseGltf(n); }));
    CURTAIN_TRY(forEach(root, "heightfields", [&](const JsonNode& n) { return appendJsonHeightfield(scene_, n, baseDir_, [&](const JsonNode& o) { return readMaterial(o); }); }));
    if (!root.has("camera")) {
      frameSceneBounds(scene_);
      scene_.hasCamera = false;  // the framing is ours, not the file's
    }
    if (moves_ && !time_ && !hasMotion(scene_)) {
      scene_.warnings.push_back(file_ + ": objects have a \"velocity\" or \"motion\" but the "
                                "camera's shutter interval is empty, so nothing is blurred (give "
                                "\"shutter\": [open, close])");
    }
    return {};
  }

 private:
  static Status readInto(const JsonNode& node, glm::vec3& out) {
    Result<glm::vec3> c = readColor(node);
    if (!c) return c.error();
    out = c.value();
    return {};
  }

  template <typename F>
  static Status forEach(const JsonNode& root, const char* key, F parseOne) {
    if (!root.has(key)) return {};
    JsonNode list = root.child(key);
    CURTAIN_TRY(expectArray(list));
    for (size_t i = 0; i < list.value.size(); ++i) CURTAIN_TRY(parseOne(list.element(i)));
    return {};
  }

  Status parseMaterials(const JsonNode& node) {
    if (!node.value.is_object()) {
      return node.error("expected an object of named materials, got " + describeJson(node.value));
    }
    for (const auto& item : node.value.items()) {
      JsonNode m = node.child(item.key());
      if (item.key().empty()) return m.error("material names must not be empty");
      Result<Material> material = parseJsonMaterial(m);
      if (!material) return material.error();
      materialIndex_[item.key()] = static_cast<uint32_t>(scene_.materials.size());
      scene_.materials.push_back(material.value());
      scene_.materialNames.push_back(item.key());
      if (m.has("medium")) {
        Result<gpu::Medium> medium = parseJsonInteriorMedium(m.child("medium"));
        if (!medium) return medium.error();
        scene_.media.interior.resize(scene_.materials.size());
        scene_.media.interior.back() = medium.value();
      }
      if (m.has("dispersion")) {
        Material& mat = scene_.materials.back();
        Result<gpu::MaterialDispersion> d = parseJsonDispersion(m.child("dispersion"), mat.ior);
        if (!d) return d.error();
        scene_.dispersion.resize(scene_.materials.size());
        scene_.dispersion.back() = d.value();
        // The constant ior (RGB uses, `info`) is the d line's.
        mat.ior = float(spectral::dispersiveIor(d.value(), mat.ior, spectral::kLambdaDNm));
      }
    }
    return {};
  }

  Result<uint32_t> readMaterial(const JsonNode& owner) {
    CURTAIN_TRY(requireKey(owner, "material"));
    JsonNode node = owner.child("material");
    Result<std::string> name = readString(node);
    if (!name) return name.error();
    auto it = materialIndex_.find(name.value());
    if (it != materialIndex_.end()) return it->second;
    std::string known;
    for (const std::string& n : scene_.materialNames) known += (known.empty() ? "" : ", ") + n;
    return node.error("unknown material \"" + name.value() + "\" (defined: " +
                      (known.empty() ? "none" : known) + ")");
  }

  // Reads a required key with `read`.
  template <typename T, typename Read>
  static Status required(const JsonNode& node, const char* key, T& out, Read read) {
    CURTAIN_TRY(requireKey(node, key));
    Result<T> v = read(node.child(key));
    if (!v) return v.error();
    out = v.value();
    return {};
  }

  // "velocity": world units per unit of scene time; the object is at position + t * velocity
  // at time t of the camera's shutter (docs/distribution.md, "Motion").
  Status readVelocity(const JsonNode& node, glm::vec3& velocity) {
    CURTAIN_TRY(readOptionalKey(node, "velocity", velocity, readVec3));
    moves_ = moves_ || velocity != glm::vec3(0.0f);
    return {};
  }

  // "motion": the transform at shutter open and close (json_motion.h).
  Result<std::optional<JsonMotion>> readMotion(const JsonNode& node) {
    if (!node.has("motion")) return std::optional<JsonMotion>{};
    Result<JsonMotion> m = parseJsonMotion(node.child("motion"));
    if (!m) return m.error();
    moves_ = true;
    return std::optional<JsonMotion>(m.value());
  }

  Status parseSphere(const JsonNode& node) {
    CURTAIN_TRY(checkKeys(node, {"center", "radius", "material", "velocity", "motion"}));
    SphereDesc s;
    CURTAIN_TRY(required(node, "center", s.center, readVec3));
    CURTAIN_TRY(required(node, "radius", s.radius, readPositive));
    CURTAIN_TRY(readVelocity(node, s.velocity));
    Result<std::optional<JsonMotion>> motion = readMotion(node);
    if (!motion) return motion.error();
    if (motion.value()) {
      Result<std::vector<SphereKey>> keys = sphereMotionKeys(*motion.value(), s, node.child("motion"));
      if (!keys) return keys.error();
      s.motionKeys = std::move(keys.value());
    }
    Result<uint32_t> material = readMaterial(node);
    if (!material) return material.error();
    s.material = material.value();
    scene_.spheres.push_back(s);
    return {};
  }

  Status parseCone(const JsonNode& node) {
    CURTAIN_TRY(checkKeys(node, {"base", "baseRadius", "apex", "apexRadius", "material"}));
    ConeDesc c;
    CURTAIN_TRY(required(node, "base", c.base, readVec3));
    CURTAIN_TRY(required(node, "baseRadius", c.baseRadius, readNonNegative));
    CURTAIN_TRY(required(node, "apex", c.apex, readVec3));
    CURTAIN_TRY(required(node, "apexRadius", c.apexRadius, readNonNegative));
    if (c.base == c.apex) return node.child("apex").error("coincides with base");
    if (c.baseRadius == 0.0f && c.apexRadius == 0.0f) {
      return node.error("baseRadius and apexRadius must not both be 0");
    }
    Result<uint32_t> material = readMaterial(node);
    if (!material) return material.error();
    c.material = material.value();
    scene_.cones.push_back(c);
    return {};
  }

  static Result<std::vector<glm::vec3>> readVec3List(const JsonNode& node) {
    CURTAIN_TRY(expectArray(node));
    std::vector<glm::vec3> out;
    out.reserve(node.value.size());
    for (size_t i = 0; i < node.value.size(); ++i) {
      Result<glm::vec3> v = readVec3(node.element(i));
      if (!v) return v.error();
      out.push_back(v.value());
    }
    return out;
  }

  // A mesh entry's or an instance's "transform", "velocity" and "motion" into `instance`.
  Status readPlacement(const JsonNode& node, MeshInstance& instance) {
    if (node.has("transform")) {
      Result<glm::mat4> t = parseJsonTransform(node.child("transform"));
      if (!t) return t.error();
      instance.objectToWorld = t.value();
    }
    CURTAIN_TRY(readVelocity(node, instance.velocity));
    Result<std::optional<JsonMotion>> motion = readMotion(node);
    if (!motion) return motion.error();
    if (motion.value()) instance.motionKeys = meshMotionKeys(*motion.value(), instance.objectToWorld);
    return {};
  }

  Status parseMesh(const JsonNode& node) {
    CURTAIN_TRY(checkKeys(node, {"name", "positions", "indices", "normals", "material", "transform",
                                 "velocity", "motion", "placed"}));
    Mesh mesh;
    mesh.name = "mesh " + node.pointer.substr(node.pointer.rfind('/') + 1);
    if (node.has("name")) {
      Result<std::string> name = readString(node.child("name"));
      if (!name) return name.error();
      mesh.name = name.value();
    }
    CURTAIN_TRY(required(node, "positions", mesh.positions, readVec3List));
    if (mesh.positions.empty()) return node.child("positions").error("must not be empty");
    CURTAIN_TRY(requireKey(node, "indices"));
    JsonNode indices = node.child("indices");
    CURTAIN_TRY(expectArray(indices));
    if (indices.value.size() % 3 != 0) {
      return indices.error("has " + std::to_string(indices.value.size()) +
                           " indices, not a multiple of 3");
    }
    for (size_t i = 0; i < indices.value.size(); ++i) {
      JsonNode index = indices.element(i);
      Result<uint32_t> v = readInteger(index, 0, 0xFFFFFFFEu);
      if (!v) return v.error();
      if (v.value() >= mesh.positions.size()) {
        return index.error("index " + std::to_string(v.value()) + " is out of range (" +
                           std::to_string(mesh.positions.size()) + " vertices)");
      }
      mesh.indices.push_back(v.value());
    }
    if (node.has("normals")) {
      JsonNode normals = node.child("normals");
      Result<std::vector<glm::vec3>> n = readVec3List(normals);
      if (!n) return n.error();
      if (n.value().size() != mesh.positions.size()) {
        return normals.error("has " + std::to_string(n.value().size()) + " normals for " +
                             std::to_string(mesh.positions.size()) + " positions");
      }
      for (size_t i = 0; i < n.value().size(); ++i) {
        if (glm::length(n.value()[i]) == 0.0f) return normals.element(i).error("normal is zero");
        mesh.normals.push_back(glm::normalize(n.value()[i]));
      }
    }
    Result<uint32_t> material = readMaterial(node);
    if (!material) return material.error();
    mesh.material = material.value();
    MeshInstance instance{static_cast<uint32_t>(scene_.meshes.size()), glm::mat4(1.0f)};
    CURTAIN_TRY(readPlacement(node, instance));
    CURTAIN_TRY(validateMesh(mesh, scene_.materials.size(), file_ + ": " + node.pointer));
    bool placed = true;
    if (node.has("placed")) {
      Result<bool> p = readBool(node.child("placed"));
      if (!p) return p.error();
      placed = p.value();
    }
    if (node.has("name")) {
      if (!meshIndex_.emplace(mesh.name, instance.mesh).second) {
        return node.child("name").error("mesh name '" + mesh.name + "' is used twice");
      }
    }
    scene_.meshes.push_back(std::move(mesh));
    if (placed) scene_.instances.push_back(instance);
    return {};
  }

  // One more placement of a named mesh (docs/instancing.md): its own transform, velocity and
  // motion, as a mesh entry has them.
  Status parseInstance(const JsonNode& node) {
    CURTAIN_TRY(checkKeys(node, {"mesh", "transform", "velocity", "motion"}));
    CURTAIN_TRY(requireKey(node, "mesh"));
    Result<std::string> name = readString(node.child("mesh"));
    if (!name) return name.error();
    auto it = meshIndex_.find(name.value());
    if (it == meshIndex_.end()) {
      return node.child("mesh").error("no mesh is named '" + name.value() + "'");
    }
    MeshInstance instance{it->second, glm::mat4(1.0f)};
    CURTAIN_TRY(readPlacement(node, instance));
    scene_.instances.push_back(instance);
    return {};
  }

  Status parseGltf(const JsonNode& node) {
    CURTAIN_TRY(checkKeys(node, {"file", "transform", "velocity", "motion"}));
    std::string file;
    CURTAIN_TRY(required(node, "file", file, readString));
    glm::mat4 transform(1.0f);
    if (node.has("transform")) {
      Result<glm::mat4> t = parseJsonTransform(node.child("transform"));
      if (!t) return t.error();
      transform = t.value();
    }
    glm::vec3 velocity(0.0f);
    CURTAIN_TRY(readVelocity(node, velocity));
    Result<std::optional<JsonMotion>> motion = readMotion(node);
    if (!motion) return motion.error();
    std::filesystem::path path(file);
    if (path.is_relative()) path = baseDir_ / path;
    const size_t firstInstance = scene_.instances.size();
    Status appended = appendGltf(scene_, path, transform);
    if (!appended) return node.child("file").error(appended.error().message);
    // The whole file moves as one rigid body on top of any motion of its own (its animations).
    for (size_t i = firstInstance; i < scene_.instances.size(); ++i) {
      MeshInstance& instance = scene_.instances[i];
      instance.velocity += velocity;
      if (motion.value()) instance.motionKeys = composeMotionKeys(*motion.value(), instance);
      moves_ = moves_ || !instance.motionKeys.empty();
    }
    return {};
  }

  Scene& scene_;
  const std::string& file_;
  std::filesystem::path baseDir_;
  std::map<std::string, uint32_t> materialIndex_;
  std::map<std::string, uint32_t> meshIndex_;  // named "meshes" entries, for "instances"
  bool moves_ = false;  // some "velocity" is not zero, or something has a "motion"
  std::optional<double> time_;  // the instant to sample motion at, instead of the shutter
};

}  // namespace

Result<Scene> parseJsonScene(const std::string& text, const std::string& nameForErrors,
                             const std::filesystem::path& baseDir, std::optional<double> time) {
  // Comments are allowed: scenes are written and annotated by hand.
  Result<Json> parsed = parseJsonDocument(text, nameForErrors, true);
  if (!parsed) return parsed.error();
  const Json& document = parsed.value();
  Scene scene;
  scene.source = nameForErrors;
  JsonSceneParser parser(scene, nameForErrors, baseDir, time);
  CURTAIN_TRY(parser.parse(document));
  CURTAIN_TRY(validateScene(scene));
  return scene;
}

Result<Scene> loadJsonScene(const std::filesystem::path& path, std::optional<double> time) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return makeError(path.string(), std::filesystem::exists(path, ec) ? "not a regular file"
                                                                       : "file not found");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return makeError(path.string(), "cannot read file");
  Result<Scene> scene =
      parseJsonScene(text.str(), path.filename().string(), path.parent_path(), time);
  if (!scene) return scene.error();
  scene.value().source = path.string();
  return scene;
}

}  // namespace curtain
