#include "json_scene_parts.h"

#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace curtain {
namespace {

constexpr float kDegrees = 3.14159265358979f / 180.0f;

// An angle in degrees in (0, maxDegrees] (or [0, maxDegrees] when zero is allowed).
Result<float> readAngle(const JsonNode& node, float maxDegrees, bool allowZero) {
  Result<float> v = readNumber(node);
  const bool ok = v && (allowZero ? v.value() >= 0.0f : v.value() > 0.0f) && v.value() <= maxDegrees;
  if (!ok) {
    std::ostringstream range;
    range << (allowZero ? "from 0 to " : "greater than 0 and at most ") << maxDegrees;
    return node.error("expected an angle in degrees " + range.str() + ", got " +
                      describeJson(node.value));
  }
  return v.value();
}

Result<uint32_t> readProjection(const JsonNode& node) {
  Result<std::string> s =
      readChoice(node, {"pinhole", "thinlens", "fisheye", "equirectangular", "dome"});
  if (!s) return s.error();
  const std::string& p = s.value();
  if (p == "pinhole") return gpu::CAMERA_PINHOLE;
  if (p == "thinlens") return gpu::CAMERA_THIN_LENS;
  if (p == "fisheye") return gpu::CAMERA_FISHEYE;
  if (p == "equirectangular") return gpu::CAMERA_EQUIRECTANGULAR;
  return gpu::CAMERA_DOME;
}

// {"axis": [3], "angle": degrees} or {"quaternion": [x, y, z, w]} (stored like glTF), as a unit
// quaternion in double (motion slerps it).
Result<glm::dquat> readRotation(const JsonNode& node) {
  if (node.has("quaternion")) {
    CURTAIN_TRY(checkKeys(node, {"quaternion"}));
    JsonNode q = node.child("quaternion");
    Result<glm::vec4> v = readVec4(q);
    if (!v) return v.error();
    if (glm::length(v.value()) == 0.0f) return q.error("quaternion must not be zero");
    const glm::dvec4 n = glm::normalize(glm::dvec4(v.value()));
    return glm::dquat(n.w, n.x, n.y, n.z);
  }
  CURTAIN_TRY(checkKeys(node, {"axis", "angle"}));
  glm::vec3 axis(0.0f);
  float angle = 0.0f;
  CURTAIN_TRY(readRequiredKey(node, "axis", axis, readDirection));
  CURTAIN_TRY(readRequiredKey(node, "angle", angle, readNumber));
  return glm::angleAxis(double(angle) * double(kDegrees), glm::normalize(glm::dvec3(axis)));
}

Result<glm::vec3> readScale(const JsonNode& node) {
  const Error bad = node.error("expected a non-zero number or an array of 3 non-zero numbers, got " +
                               describeJson(node.value));
  glm::vec3 s;
  if (node.value.is_number()) {
    Result<float> v = readNumber(node);
    if (!v) return bad;
    s = glm::vec3(v.value());
  } else {
    Result<glm::vec3> v = readVec3(node);
    if (!v) return bad;
    s = v.value();
  }
  // A zero scale flattens the object and leaves its normals undefined (no inverse transpose).
  if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f) return bad;
  return s;
}

// Point, spot and directional lights (`type` already checked).
Result<Light> parsePunctualLight(const JsonNode& node, const std::string& type) {
  glm::vec3 position(0.0f), direction(0.0f, -1.0f, 0.0f), intensity(1.0f);
  if (type == "directional") {
    CURTAIN_TRY(checkKeys(node, {"type", "direction", "irradiance"}));
    CURTAIN_TRY(readRequiredKey(node, "direction", direction, readDirection));
    CURTAIN_TRY(readOptionalKey(node, "irradiance", intensity, readColor));
    return makeDirectionalLight(direction, intensity);
  }
  if (type == "point") {
    CURTAIN_TRY(checkKeys(node, {"type", "position", "intensity", "falloff"}));
    CURTAIN_TRY(readRequiredKey(node, "position", position, readVec3));
    CURTAIN_TRY(readOptionalKey(node, "intensity", intensity, readColor));
    std::string falloff = "inverse-square";
    CURTAIN_TRY(readOptionalKey(node, "falloff", falloff, [](const JsonNode& n) { return readChoice(n, {"inverse-square", "none"}); }));
    return makePointLight(position, intensity, falloff == "inverse-square");
  }
  CURTAIN_TRY(checkKeys(node, {"type", "position", "direction", "intensity", "innerAngle", "outerAngle"}));
  CURTAIN_TRY(readRequiredKey(node, "position", position, readVec3));
  CURTAIN_TRY(readRequiredKey(node, "direction", direction, readDirection));
  CURTAIN_TRY(readOptionalKey(node, "intensity", intensity, readColor));
  // KHR_lights_punctual's defaults and limits: 0 <= inner < outer <= 90 degrees.
  float inner = 0.0f, outer = 45.0f;
  CURTAIN_TRY(readOptionalKey(node, "innerAngle", inner, [](const JsonNode& n) { return readAngle(n, 90.0f, true); }));
  CURTAIN_TRY(readOptionalKey(node, "outerAngle", outer, [](const JsonNode& n) { return readAngle(n, 90.0f, false); }));
  if (inner >= outer) {
    std::ostringstream m;
    m << "innerAngle " << inner << " must be less than outerAngle " << outer;
    return node.error(m.str());
  }
  return makeSpotLight(position, direction, intensity, inner * kDegrees, outer * kDegrees);
}

}  // namespace

Result<Camera> parseJsonCamera(const JsonNode& node) {
  CURTAIN_TRY(checkKeys(node, {"position", "lookAt", "up", "fov", "aperture", "focusDistance",
                               "projection", "fisheyeFov", "shutter"}));
  Camera cam;
  CURTAIN_TRY(readRequiredKey(node, "position", cam.position, readVec3));
  CURTAIN_TRY(readRequiredKey(node, "lookAt", cam.target, readVec3));
  if (cam.target == cam.position) return node.child("lookAt").error("coincides with position");
  CURTAIN_TRY(readOptionalKey(node, "up", cam.up, readDirection));
  const glm::vec3 forward = glm::normalize(cam.target - cam.position);
  if (glm::length(glm::cross(forward, cam.up)) < 1e-6f) {
    if (!node.has("up")) {
      return node.error("the default up [0, 1, 0] is parallel to the view direction; give \"up\"");
    }
    return node.child("up").error("is parallel to the view direction");
  }
  float fov = 45.0f;
  CURTAIN_TRY(readOptionalKey(node, "fov", fov, [](const JsonNode& n) { return readAngle(n, 179.0f, false); }));
  cam.verticalFovRadians = fov * kDegrees;
  CURTAIN_TRY(readOptionalKey(node, "aperture", cam.lensRadius, readNonNegative));
  cam.focusDistance = glm::length(cam.target - cam.position);
  CURTAIN_TRY(readOptionalKey(node, "focusDistance", cam.focusDistance, readPositive));
  cam.projection = cam.lensRadius > 0.0f ? gpu::CAMERA_THIN_LENS : gpu::CAMERA_PINHOLE;
  CURTAIN_TRY(readOptionalKey(node, "projection", cam.projection, readProjection));
  float fisheye = 180.0f;
  CURTAIN_TRY(readOptionalKey(node, "fisheyeFov", fisheye, [](const JsonNode& n) { return readAngle(n, 360.0f, false); }));
  cam.fisheyeFovRadians = fisheye * kDegrees;
  if (node.has("shutter")) {
    JsonNode shutter = node.child("shutter");
    Result<std::vector<float>> s = readNumbers(shutter, 2);
    if (!s) return s.error();
    if (s.value()[1] < s.value()[0]) {
      return shutter.error("closes (" + describeJson(shutter.value[1]) + ") before it opens (" +
                           describeJson(shutter.value[0]) + ")");
    }
    cam.shutterOpen = s.value()[0];
    cam.shutterClose = s.value()[1];
  }
  return cam;
}

Result<RenderSettings> parseJsonSettings(const JsonNode& node, const RenderSettings& defaults) {
  CURTAIN_TRY(checkKeys(node, {"width", "height", "spp", "maxDepth", "seed", "minContribution"}));
  RenderSettings s = defaults;
  auto dimension = [](const JsonNode& n) { return readInteger(n, 1, 65536); };
  CURTAIN_TRY(readOptionalKey(node, "width", s.width, dimension));
  CURTAIN_TRY(readOptionalKey(node, "height", s.height, dimension));
  CURTAIN_TRY(readOptionalKey(node, "spp", s.samplesPerPixel, [](const JsonNode& n) { return readInteger(n, 1, 1u << 24); }));
  CURTAIN_TRY(readOptionalKey(node, "maxDepth", s.maxDepth, [](const JsonNode& n) { return readInteger(n, 1, gpu::MAX_RAY_DEPTH_LIMIT); }));
  CURTAIN_TRY(readOptionalKey(node, "seed", s.seed, [](const JsonNode& n) { return readInteger(n, 0, 0xFFFFFFFFu); }));
  CURTAIN_TRY(readOptionalKey(node, "minContribution", s.minContribution, readNonNegative));
  return s;
}

Result<Material> parseJsonMaterial(const JsonNode& node) {
  CURTAIN_TRY(checkKeys(node, {"kd", "ks", "shininess", "kr", "kt", "ior", "absorption", "emission",
                               "roughness", "fresnel", "conductor", "normalized", "thin",
                               "dispersion",  // json_dispersion.h, read by the caller
                               "medium"}));  // "medium": json_media.h, read by the caller
  Material m{};
  m.phongExponent = 1.0f;
  m.ior = 1.0f;
  CURTAIN_TRY(readOptionalKey(node, "kd", m.diffuse, readColor));
  CURTAIN_TRY(readOptionalKey(node, "ks", m.specular, readColor));
  CURTAIN_TRY(readOptionalKey(node, "shininess", m.phongExponent, readNonNegative));
  CURTAIN_TRY(readOptionalKey(node, "kr", m.reflection, readColor));
  CURTAIN_TRY(readOptionalKey(node, "kt", m.transmission, readColor));
  CURTAIN_TRY(readOptionalKey(node, "ior", m.ior, readPositive));
  CURTAIN_TRY(readOptionalKey(node, "absorption", m.absorption, readColor));
  CURTAIN_TRY(readOptionalKey(node, "emission", m.emission, readColor));
  CURTAIN_TRY(readOptionalKey(node, "roughness", m.roughness, [](const JsonNode& n) -> Result<float> {
    Result<float> r = readNumber(n);
    if (!r || r.value() < 0.0f || r.value() > 1.0f) {
      return n.error("expected a number from 0 to 1, got " + describeJson(n.value));
    }
    return r;
  }));
  const std::pair<const char*, uint32_t> flags[] = {{"fresnel", gpu::MATERIAL_FRESNEL_DIELECTRIC},
                                                    {"conductor", gpu::MATERIAL_SCHLICK_CONDUCTOR},
                                                    {"normalized", gpu::MATERIAL_NORMALIZED},
                                                    {"thin", gpu::MATERIAL_THIN_WALLED}};
  for (const auto& [key, flag] : flags) {
    bool on = false;
    CURTAIN_TRY(readOptionalKey(node, key, on, readBool));
    if (on) m.flags |= flag;
  }
  // One Fresnel rule per material (docs/whitted.md, step 5).
  if ((m.flags & gpu::MATERIAL_FRESNEL_DIELECTRIC) && (m.flags & gpu::MATERIAL_SCHLICK_CONDUCTOR)) {
    return node.error("\"fresnel\" and \"conductor\" exclude each other");
  }
  return m;
}

Result<JsonLight> parseJsonLight(const JsonNode& node) {
  if (!node.value.is_object()) return node.error("expected an object, got " + describeJson(node.value));
  CURTAIN_TRY(requireKey(node, "type"));
  Result<std::string> type = readChoice(node.child("type"), {"point", "spot", "directional",
                                                             "rectangle", "disk", "sphere"});
  if (!type) return type.error();
  if (isAreaLightType(type.value())) return parseJsonAreaLight(node, type.value());
  Result<Light> punctual = parsePunctualLight(node, type.value());
  if (!punctual) return punctual.error();
  return JsonLight{punctual.value(), false};
}

Result<glm::mat4> parseJsonTransform(const JsonNode& node) {
  if (node.has("matrix")) {
    CURTAIN_TRY(checkKeys(node, {"matrix"}));
    JsonNode matrix = node.child("matrix");
    Result<std::vector<float>> v = readNumbers(matrix, 16);
    if (!v) return v.error();
    glm::mat4 m;
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m[c][r] = v.value()[static_cast<size_t>(4 * c + r)];
    }
    if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f) {
      return matrix.error("is not affine (elements 3, 7, 11, 15 must be 0, 0, 0, 1)");
    }
    if (glm::determinant(glm::mat3(m)) == 0.0f) return matrix.error("is singular");
    return m;
  }
  Result<TrsTransform> trs = parseJsonTrs(node);
  if (!trs) return trs.error();
  return glm::mat4(trs.value().matrix());
}

Result<TrsTransform> parseJsonTrs(const JsonNode& node) {
  CURTAIN_TRY(checkKeys(node, {"translate", "rotate", "scale", "matrix"}));
  if (node.has("matrix")) {
    return node.child("matrix").error("a motion key takes translate, rotate and scale, not a matrix");
  }
  glm::vec3 t(0.0f), s(1.0f);
  TrsTransform trs;
  CURTAIN_TRY(readOptionalKey(node, "translate", t, readVec3));
  CURTAIN_TRY(readOptionalKey(node, "rotate", trs.rotation, readRotation));
  CURTAIN_TRY(readOptionalKey(node, "scale", s, readScale));
  trs.translation = glm::dvec3(t);
  trs.scale = glm::dvec3(s);
  return trs;
}

}  // namespace curtain
