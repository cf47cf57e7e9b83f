// Small glTF and JSON documents written to temporary files, for exact-value and error-message
// tests of the importers (the shared sample models cover the real-world files).
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace curtain::test {

inline std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = uint32_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= uint32_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= bytes[i + 2];
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

template <typename T>
void appendBytes(std::vector<uint8_t>& out, const std::vector<T>& values) {
  const size_t at = out.size();
  out.resize(at + values.size() * sizeof(T));
  std::memcpy(out.data() + at, values.data(), values.size() * sizeof(T));
  while (out.size() % 4) out.push_back(0);  // keep the next view 4-byte aligned
}

// "<suite>.<test>" of the running test: a folder name no other test shares.
inline std::string currentTestName() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

inline std::filesystem::path writeTextFile(const std::string& fileName, const std::string& text) {
  std::filesystem::path path = outputDir(currentTestName()) / fileName;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// A one-triangle glTF: positions (0,0,0) (1,0,0) (0,1,0) as accessor 0, indices 0 1 2 (u16) as
// accessor 1, mesh "Tri" with material 0, node 0, scene 0. Tests edit the JSON before writing.
inline nlohmann::json triangleGltf(const std::vector<float>& positions = {0, 0, 0, 1, 0, 0, 0, 1, 0},
                                   const std::vector<uint16_t>& indices = {0, 1, 2}) {
  std::vector<uint8_t> bytes;
  appendBytes(bytes, positions);
  const size_t indexOffset = bytes.size();
  appendBytes(bytes, indices);
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", {{{"byteLength", bytes.size()},
                    {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positions.size() * 4}},
                       {{"buffer", 0}, {"byteOffset", indexOffset}, {"byteLength", indices.size() * 2}}}},
      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", positions.size() / 3}, {"type", "VEC3"}},
                     {{"bufferView", 1}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}}}},
      {"meshes", {{{"name", "Tri"},
                   {"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"material", 0}}}}}}},
      {"materials", {{{"name", "Plain"}, {"pbrMetallicRoughness", {{"metallicFactor", 0.0}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0}};
  return j;
}

inline std::filesystem::path writeGltf(const std::string& fileName, const nlohmann::json& gltf) {
  return writeTextFile(fileName, gltf.dump(1));
}

}  // namespace curtain::test
