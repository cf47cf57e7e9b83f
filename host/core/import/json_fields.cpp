#include "json_fields.h"

#include <cmath>
#include <limits>

namespace curtain {

JsonNode JsonNode::child(const std::string& key) const {
  return JsonNode{value.at(key), pointer + "/" + escapePointerToken(key), file};
}

JsonNode JsonNode::element(size_t index) const {
  return JsonNode{value.at(index), pointer + "/" + std::to_string(index), file};
}

Error JsonNode::error(const std::string& what) const {
  return makeError(pointer.empty() ? file : file + ": " + pointer, what);
}

std::string describeJson(const Json& value) {
  std::string text = value.dump();
  constexpr size_t limit = 40;
  if (text.size() > limit) text = text.substr(0, limit) + "...";
  return text;
}

std::string escapePointerToken(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

Status checkKeys(const JsonNode& node, std::initializer_list<const char*> allowed) {
  if (!node.value.is_object()) {
    return node.error("expected an object, got " + describeJson(node.value));
  }
  for (const auto& item : node.value.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || item.key() == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    return node.child(item.key()).error("unknown key (allowed: " + list + ")");
  }
  return {};
}

Status requireKey(const JsonNode& node, const char* key) {
  if (node.has(key)) return {};
  return node.error(std::string("missing required key \"") + key + "\"");
}

Status expectArray(const JsonNode& node) {
  if (node.value.is_array()) return {};
  return node.error("expected an array, got " + describeJson(node.value));
}

Result<float> readNumber(const JsonNode& node) {
  if (!node.value.is_number()) return node.error("expected a number, got " + describeJson(node.value));
  const double v = node.value.get<double>();
  if (!std::isfinite(v) || std::abs(v) > std::numeric_limits<float>::max()) {
    return node.error("number " + describeJson(node.value) + " is out of range");
  }
  return static_cast<float>(v);
}

Result<float> readPositive(const JsonNode& node) {
  Result<float> v = readNumber(node);
  if (!v || v.value() <= 0.0f) {
    return node.error("expected a positive number, got " + describeJson(node.value));
  }
  return v;
}

Result<float> readNonNegative(const JsonNode& node) {
  Result<float> v = readNumber(node);
  if (!v || v.value() < 0.0f) {
    return node.error("expected a non-negative number, got " + describeJson(node.value));
  }
  return v;
}

Result<uint32_t> readInteger(const JsonNode& node, uint32_t min, uint32_t max) {
  const Error bad = node.error("expected an integer from " + std::to_string(min) + " to " +
                               std::to_string(max) + ", got " + describeJson(node.value));
  if (!node.value.is_number()) return bad;
  const double v = node.value.get<double>();
  if (!(v >= min && v <= max) || v != std::floor(v)) return bad;
  return static_cast<uint32_t>(v);
}

Result<bool> readBool(const JsonNode& node) {
  if (!node.value.is_boolean()) {
    return node.error("expected true or false, got " + describeJson(node.value));
  }
  return node.value.get<bool>();
}

Result<std::string> readString(const JsonNode& node) {
  if (!node.value.is_string()) return node.error("expected a string, got " + describeJson(node.value));
  return node.value.get<std::string>();
}

Result<std::string> readChoice(const JsonNode& node, std::initializer_list<const char*> choices) {
  std::string list;
  for (const char* c : choices) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
  const Error bad = node.error("expected one of " + list + ", got " + describeJson(node.value));
  if (!node.value.is_string()) return bad;
  const std::string s = node.value.get<std::string>();
  for (const char* c : choices) {
    if (s == c) return s;
  }
  return bad;
}

Result<std::vector<float>> readNumbers(const JsonNode& node, size_t count) {
  const Error bad = node.error("expected an array of " + std::to_string(count) + " numbers, got " +
                               describeJson(node.value));
  if (!node.value.is_array() || node.value.size() != count) return bad;
  std::vector<float> out(count);
  for (size_t i = 0; i < count; ++i) {
    Result<float> v = readNumber(node.element(i));
    if (!v) return v.error();
    out[i] = v.value();
  }
  return out;
}

Result<glm::vec3> readVec3(const JsonNode& node) {
  Result<std::vector<float>> v = readNumbers(node, 3);
  if (!v) return v.error();
  return glm::vec3(v.value()[0], v.value()[1], v.value()[2]);
}

Result<glm::vec4> readVec4(const JsonNode& node) {
  Result<std::vector<float>> v = readNumbers(node, 4);
  if (!v) return v.error();
  return glm::vec4(v.value()[0], v.value()[1], v.value()[2], v.value()[3]);
}

Result<glm::vec3> readDirection(const JsonNode& node) {
  Result<glm::vec3> v = readVec3(node);
  if (!v) return v;
  if (glm::length(v.value()) == 0.0f) return node.error("direction must not be zero");
  return glm::normalize(v.value());
}

Result<glm::vec3> readColor(const JsonNode& node) {
  const Error bad = node.error("expected a non-negative number or an array of 3 non-negative "
                               "numbers, got " + describeJson(node.value));
  glm::vec3 c;
  if (node.value.is_number()) {
    Result<float> v = readNumber(node);
    if (!v) return v.error();
    c = glm::vec3(v.value());
  } else if (node.value.is_array()) {
    Result<glm::vec3> v = readVec3(node);
    if (!v) return bad;
    c = v.value();
  } else {
    return bad;
  }
  if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f) return bad;
  return c;
}

}  // namespace curtain
