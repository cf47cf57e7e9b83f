// Typed, path-aware reading of JSON values for the Curtain scene format (scenes/FORMAT.md).
// Every value carries its JSON pointer (RFC 6901), so each error names the file and the exact
// place: "scene.json: /spheres/2/radius: expected a positive number, got -1". Objects are read
// with checkKeys first, which rejects unknown keys: a misspelt key is an error, not a default.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "../error.h"

namespace curtain {

using Json = nlohmann::ordered_json;  // keeps the file's key order (materials are numbered by it)

// A JSON value with its place in the document.
struct JsonNode {
  const Json& value;
  std::string pointer;      // "" for the root, "/camera/fov" below it
  const std::string& file;  // name used in messages

  bool has(const char* key) const { return value.is_object() && value.contains(key); }
  JsonNode child(const std::string& key) const;  // the value must be an object holding key
  JsonNode element(size_t index) const;          // the value must be an array
  // "<file>: <pointer>: <what>" ("<file>: <what>" at the root).
  Error error(const std::string& what) const;
};

// A short rendering of a value for messages: -1, "abc", [1,2] (long values are cut at 40 chars).
std::string describeJson(const Json& value);

// RFC 6901 escaping of one key ("~" -> "~0", "/" -> "~1").
std::string escapePointerToken(const std::string& key);

// The value is an object whose keys all appear in `allowed`.
Status checkKeys(const JsonNode& node, std::initializer_list<const char*> allowed);
// The object has `key`; else "<pointer>: missing required key \"key\"".
Status requireKey(const JsonNode& node, const char* key);

Status expectArray(const JsonNode& node);
Result<float> readNumber(const JsonNode& node);          // any finite number
Result<float> readPositive(const JsonNode& node);        // > 0
Result<float> readNonNegative(const JsonNode& node);     // >= 0
Result<uint32_t> readInteger(const JsonNode& node, uint32_t min, uint32_t max);
Result<bool> readBool(const JsonNode& node);
Result<std::string> readString(const JsonNode& node);
// One of `choices`; else "expected one of "a", "b", got "c"".
Result<std::string> readChoice(const JsonNode& node, std::initializer_list<const char*> choices);
Result<glm::vec3> readVec3(const JsonNode& node);        // [x, y, z]
Result<glm::vec4> readVec4(const JsonNode& node);        // [x, y, z, w]
Result<glm::vec3> readDirection(const JsonNode& node);   // a non-zero vec3, normalised
// An RGB triple [r, g, b] or one number for all three, every channel >= 0.
Result<glm::vec3> readColor(const JsonNode& node);
Result<std::vector<float>> readNumbers(const JsonNode& node, size_t count);

// Reads `key` of `node` with `read` into `out` when present; an absent key keeps `out`.
template <typename T, typename Read>
Status readOptionalKey(const JsonNode& node, const char* key, T& out, Read read) {
  if (!node.has(key)) return {};
  Result<T> value = read(node.child(key));
  if (!value) return value.error();
  out = value.value();
  return {};
}

// As readOptionalKey, but an absent key is "missing required key".
template <typename T, typename Read>
Status readRequiredKey(const JsonNode& node, const char* key, T& out, Read read) {
  CURTAIN_TRY(requireKey(node, key));
  return readOptionalKey(node, key, out, read);
}

}  // namespace curtain
