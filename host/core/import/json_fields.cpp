#include "json_fields.h"

#include <algorithm>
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

namespace {

// Appends at most `budget` characters of `value`'s JSON text to `out` and returns false when it
// stopped short. Never dumps more than it quotes: a container is walked element by element, so a
// value nested 10^5 deep costs at most `budget` levels of recursion.
bool appendJsonPrefix(const Json& value, size_t budget, std::string& out) {
  const size_t start = out.size();
  auto room = [&] { return start + budget > out.size() ? start + budget - out.size() : 0; };
  auto put = [&](const std::string& text) {
    const size_t n = std::min(text.size(), room());
    out.append(text, 0, n);
    return n == text.size();
  };
  if (value.is_array() || value.is_object()) {
    if (!put(value.is_array() ? "[" : "{")) return false;
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (!first && !put(",")) return false;
      first = false;
      if (value.is_object() && !put(Json(it.key()).dump() + ":")) return false;
      if (room() == 0 || !appendJsonPrefix(*it, room(), out)) return false;
    }
    return put(value.is_array() ? "]" : "}");
  }
  if (value.is_string()) {
    // Only the quoted part of a long string is escaped.
    const std::string& s = value.get_ref<const std::string&>();
    return put(Json(s.substr(0, budget)).dump()) && s.size() <= budget;
  }
  return put(value.dump());  // a number, true, false or null: short
}

}  // namespace

std::string describeJson(const Json& value) {
  constexpr size_t limit = 40;
  std::string text;
  if (!appendJsonPrefix(value, limit, text)) text += "...";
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
