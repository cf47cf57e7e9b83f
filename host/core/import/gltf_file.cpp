#include "gltf_file.h"

#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <system_error>

#include "json_document.h"

namespace curtain {
namespace {

constexpr uint32_t kChunkJson = 0x4E4F534Au;  // "JSON", little-endian (glTF 2.0 §4.4.3.1)
constexpr uint32_t kChunkBin = 0x004E4942u;   // "BIN\0"

uint32_t readU32(const std::vector<unsigned char>& b, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | b[at + size_t(i)];  // little-endian on any host
  return v;
}

Error malformed(const std::string& file, const std::string& why) {
  return makeError(file, "malformed glTF: " + why);
}

// The JSON chunk's [offset, offset + size) and the BIN chunk's length (0 when there is none).
struct GlbLayout {
  size_t jsonOffset = 0, jsonSize = 0;
  uint64_t binSize = 0;
  bool hasBin = false;
};

Result<GlbLayout> checkGlbContainer(const std::vector<unsigned char>& b, const std::string& file) {
  if (b.size() < 20) return malformed(file, "a GLB needs at least 20 bytes, the file has " +
                                                std::to_string(b.size()));
  const uint32_t version = readU32(b, 4), length = readU32(b, 8);
  if (version != 2) return malformed(file, "GLB version " + std::to_string(version) + ", expected 2");
  if (length > b.size()) {
    return malformed(file, "the GLB header gives a length of " + std::to_string(length) +
                               " bytes, the file has " + std::to_string(b.size()));
  }
  GlbLayout layout;
  const uint64_t jsonLength = readU32(b, 12);
  if (readU32(b, 16) != kChunkJson) return malformed(file, "the first GLB chunk is not JSON");
  if (jsonLength == 0 || 20 + jsonLength > length) {
    return malformed(file, "the JSON chunk's length " + std::to_string(jsonLength) +
                               " does not fit the GLB's " + std::to_string(length) + " bytes");
  }
  layout.jsonOffset = 20;
  layout.jsonSize = size_t(jsonLength);
  const uint64_t binHeader = 20 + jsonLength;
  if (binHeader == length) return layout;  // no BIN chunk
  if (binHeader + 8 > length) {
    return malformed(file, std::to_string(length - binHeader) +
                               " stray bytes after the JSON chunk (a chunk header needs 8)");
  }
  const uint64_t binLength = readU32(b, size_t(binHeader));
  if (readU32(b, size_t(binHeader) + 4) != kChunkBin) {
    return malformed(file, "the second GLB chunk is not BIN");
  }
  // The chunk's own 8-byte header counts too (tinygltf 2.7 leaves it out and reads past the end).
  if (binHeader + 8 + binLength > length) {
    return malformed(file, "the BIN chunk's length " + std::to_string(binLength) +
                               " runs past the GLB's " + std::to_string(length) + " bytes");
  }
  layout.binSize = binLength;
  layout.hasBin = true;
  return layout;
}

Status checkBuffers(const Json& doc, const GlbLayout* glb, const std::string& file) {
  if (!doc.is_object() || !doc.contains("buffers")) return {};
  const Json& buffers = doc.at("buffers");
  if (!buffers.is_array()) return malformed(file, "\"buffers\" is not an array");
  for (size_t i = 0; i < buffers.size(); ++i) {
    const Json& buffer = buffers[i];
    const std::string where = "buffer " + std::to_string(i);
    if (!buffer.is_object()) return malformed(file, where + " is not an object");
    if (!buffer.contains("byteLength")) return malformed(file, where + " has no byteLength");
    const Json& length = buffer.at("byteLength");
    if (!length.is_number_unsigned() || length.get<uint64_t>() < 1) {
      return malformed(file, where + ": byteLength " + describeJson(length) +
                                 " is not an integer >= 1");
    }
    // A GLB's buffer 0 without a uri is the BIN chunk (§4.4.3.2).
    if (glb && i == 0 && !buffer.contains("uri") && length.get<uint64_t>() > glb->binSize) {
      return malformed(file, where + ": byteLength " + std::to_string(length.get<uint64_t>()) +
                                 " is larger than the BIN chunk (" +
                                 std::to_string(glb->binSize) + " bytes)");
    }
  }
  return {};
}

bool fileExists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string expandPath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void*) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (err) *err = "not a regular file";
    return false;
  }
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    if (err) *err = ec.message();
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (err) *err = "cannot open file";
    return false;
  }
  try {
    out->resize(size_t(size));
  } catch (const std::exception&) {
    if (err) *err = "cannot hold its " + std::to_string(size) + " bytes in memory";
    return false;
  }
  if (!in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
    if (err) *err = "cannot read file";
    return false;
  }
  return true;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing is not supported";
  return false;
}

}  // namespace

bool isGlb(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

Status checkGltfBytes(const std::vector<unsigned char>& bytes, const std::string& file) {
  if (bytes.size() > std::numeric_limits<uint32_t>::max()) {
    return malformed(file, "files of 4 GiB or more are not supported");
  }
  std::optional<GlbLayout> glb;
  std::string text;
  if (isGlb(bytes)) {
    Result<GlbLayout> layout = checkGlbContainer(bytes, file);
    if (!layout) return layout.error();
    glb = layout.value();
    text.assign(reinterpret_cast<const char*>(bytes.data()) + glb->jsonOffset, glb->jsonSize);
  } else {
    text.assign(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  Result<Json> doc = parseJsonDocument(text, "", false);
  if (!doc) {
    std::string why = doc.error().message;
    const std::string prefix = "malformed JSON: ";
    if (why.compare(0, prefix.size(), prefix) == 0) why = why.substr(prefix.size());
    return malformed(file, why);
  }
  return checkBuffers(doc.value(), glb ? &*glb : nullptr, file);
}

tinygltf::FsCallbacks gltfFileCallbacks() {
  return tinygltf::FsCallbacks{fileExists, expandPath, readWholeFile, refuseWrite, nullptr};
}

}  // namespace curtain
