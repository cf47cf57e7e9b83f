#include "environment_map.h"

#include <stb_image.h>
#include <tinyexr.h>

#include <algorithm>
#include <climits>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "../texture/image_limits.h"

namespace curtain {
namespace {

std::string sizeText(long long w, long long h) {
  return std::to_string(w) + " x " + std::to_string(h);
}

Status checkSize(const std::string& path, long long w, long long h) {
  if (w <= 0 || h <= 0) return makeError(path, "the image has no texels (" + sizeText(w, h) + ")");
  if (w > kEnvironmentMaxWidth || h > kEnvironmentMaxHeight) {
    return makeError(path, "the image is " + sizeText(w, h) + " texels, larger than the limit " +
                               sizeText(kEnvironmentMaxWidth, kEnvironmentMaxHeight));
  }
  return {};
}

std::string tinyexrReason(const char* err) {
  std::string why = err ? err : "unknown tinyexr error";
  if (err) FreeEXRErrorMessage(err);
  return why;
}

// Copies `channels`-strided float RGB(A) into the map, refusing non-finite and too large
// components and clamping negative ones to 0.
Result<EnvironmentMap> fromFloats(const std::string& path, const float* data, int w, int h,
                                  int channels) {
  EnvironmentMap map;
  map.width = uint32_t(w);
  map.height = uint32_t(h);
  map.texels.resize(size_t(w) * size_t(h));
  for (size_t i = 0; i < map.texels.size(); ++i) {
    glm::vec3 t(data[channels * i], data[channels * i + 1], data[channels * i + 2]);
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(t[c]) || t[c] > kEnvironmentMaxTexel) {
        size_t x = i % size_t(w), y = i / size_t(w);
        return makeError(path, "texel (" + std::to_string(x) + ", " + std::to_string(y) +
                                   ") has component " + std::to_string(t[c]) +
                                   " (must be finite and at most 1e30)");
      }
      if (t[c] < 0.0f || std::signbit(t[c])) {
        t[c] = 0.0f;
        ++map.clampedNegativeComponents;
      }
    }
    map.texels[i] = t;
  }
  return map;
}

// The run-length encoded scanlines of a Radiance HDR file walked as stb_image's decoder walks
// them (Ward's "new" RLE: per scanline 2, 2, the width in two bytes, then each of the four
// components as runs (count > 128: one value count - 128 times) and dumps (count bytes)). stb
// 2.27 never advances on a count of 0 and reads zeros past the end of its buffer, so a truncated
// or zero-count scanline would loop forever (found by the image fuzz target); such files are
// refused here first. A scanline that does not start with the RLE marker makes stb read the rest
// of the image flat, which always ends.
Status checkHdrScanlines(const std::vector<unsigned char>& bytes, int w, int h,
                         const std::string& path) {
  if (w < 8 || w >= 32768) return {};  // stb reads such images flat
  // The pixels start after the header's blank line and the resolution line.
  const std::string text(bytes.begin(), bytes.end());
  size_t pos = text.find("\n\n");
  if (pos == std::string::npos) return makeError(path, "Radiance HDR header has no end");
  pos = text.find('\n', pos + 2);
  if (pos == std::string::npos) return makeError(path, "Radiance HDR resolution line has no end");
  ++pos;
  const size_t end = bytes.size();
  for (int y = 0; y < h; ++y) {
    if (pos + 4 > end) return makeError(path, "Radiance HDR data ends at scanline " + std::to_string(y));
    if (bytes[pos] != 2 || bytes[pos + 1] != 2 || (bytes[pos + 2] & 0x80)) return {};
    const int length = (bytes[pos + 2] << 8) | bytes[pos + 3];
    if (length != w) {
      return makeError(path, "Radiance HDR scanline " + std::to_string(y) + " has length " +
                                 std::to_string(length) + ", not the width " + std::to_string(w));
    }
    pos += 4;
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < w;) {
        if (pos >= end) {
          return makeError(path, "Radiance HDR data ends inside scanline " + std::to_string(y));
        }
        int count = bytes[pos++];
        const bool run = count > 128;
        if (run) count -= 128;
        if (count == 0 || count > w - i) {
          return makeError(path, "Radiance HDR scanline " + std::to_string(y) +
                                     " has a run-length count of " + std::to_string(count) +
                                     " with " + std::to_string(w - i) + " pixels left");
        }
        const size_t need = run ? 1 : size_t(count);
        if (pos + need > end) {
          return makeError(path, "Radiance HDR data ends inside scanline " + std::to_string(y));
        }
        pos += need;
        i += count;
      }
    }
  }
  return {};
}

Result<EnvironmentMap> decodeHdr(const std::vector<unsigned char>& bytes, const std::string& path) {
  const auto* p = bytes.data();
  const int size = int(bytes.size());
  if (!stbi_is_hdr_from_memory(p, size)) return makeError(path, "not a Radiance HDR (RGBE) file");
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(p, size, &w, &h, &n)) {
    return makeError(path, std::string("cannot read the Radiance HDR header: ") +
                               stbi_failure_reason());
  }
  CURTAIN_TRY(checkSize(path, w, h));
  CURTAIN_TRY(checkImageDimensions(w, h, bytes.size(), kEnvironmentMaxWidth,
                                   kEnvironmentMaxHeight, path));
  CURTAIN_TRY(checkHdrScanlines(bytes, w, h, path));
  float* data = stbi_loadf_from_memory(p, size, &w, &h, &n, 3);
  if (!data) {
    return makeError(path, std::string("cannot decode the Radiance HDR file: ") +
                               stbi_failure_reason());
  }
  Result<EnvironmentMap> map = fromFloats(path, data, w, h, 3);
  stbi_image_free(data);
  return map;
}

// The header and image of one EXR file, freed however decoding ends (tinyexr 1.0.1's LoadEXR
// leaks both on its error paths, so its lower-level calls are used instead).
struct ExrFile {
  EXRHeader header;
  EXRImage image;
  bool imageLoaded = false;
  ExrFile() {
    InitEXRHeader(&header);
    InitEXRImage(&image);
  }
  // On failure LoadEXRImageFromMemory frees the image itself (tinyexr 1.0.1's DecodeEXRImage),
  // leaving the pointers dangling: only a loaded image is freed here.
  ~ExrFile() {
    if (imageLoaded) FreeEXRImage(&image);
    FreeEXRHeader(&header);  // tinyexr fills (allocates) the header even when parsing fails
  }
};

// The channel named `name`, or -1.
int exrChannel(const EXRHeader& header, const char* name) {
  for (int c = 0; c < header.num_channels; ++c) {
    if (std::strcmp(header.channels[c].name, name) == 0) return c;
  }
  return -1;
}

Result<EnvironmentMap> decodeExr(const std::vector<unsigned char>& bytes, const std::string& path) {
  EXRVersion version;
  if (ParseEXRVersionFromMemory(&version, bytes.data(), bytes.size()) != TINYEXR_SUCCESS) {
    return makeError(path, "not an OpenEXR file (no valid version header)");
  }
  if (version.multipart || version.non_image) {
    return makeError(path, "multi-part and deep OpenEXR files are not supported");
  }
  ExrFile exr;
  const char* err = nullptr;
  if (ParseEXRHeaderFromMemory(&exr.header, &version, bytes.data(), bytes.size(), &err) !=
      TINYEXR_SUCCESS) {
    return makeError(path, "cannot read the OpenEXR header: " + tinyexrReason(err));
  }
  const EXRHeader& header = exr.header;
  const long long w = (long long)header.data_window.max_x - header.data_window.min_x + 1;
  const long long h = (long long)header.data_window.max_y - header.data_window.min_y + 1;
  CURTAIN_TRY(checkSize(path, w, h));
  CURTAIN_TRY(checkImageDimensions(w, h, bytes.size(), kEnvironmentMaxWidth,
                                   kEnvironmentMaxHeight, path));
  // R, G, B; a file with one channel (whatever its name) is grey.
  int rgb[3] = {exrChannel(header, "R"), exrChannel(header, "G"), exrChannel(header, "B")};
  if (header.num_channels == 1) rgb[0] = rgb[1] = rgb[2] = 0;
  if (rgb[0] < 0 || rgb[1] < 0 || rgb[2] < 0) {
    return makeError(path, "the OpenEXR file has no R, G and B channels (and more than one)");
  }
  for (int c = 0; c < header.num_channels; ++c) {
    header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
  }
  // The channel count is set before decoding: the FreeEXRImage that tinyexr calls when a chunk
  // fails to decode frees the per-channel planes by it, and would leak them at 0.
  exr.image.num_channels = header.num_channels;
  int rc = TINYEXR_ERROR_INVALID_DATA;
  try {  // tinyexr allocates with std::vector inside
    rc = LoadEXRImageFromMemory(&exr.image, &exr.header, bytes.data(), bytes.size(), &err);
  } catch (const std::exception& e) {
    return makeError(path, std::string("cannot decode the OpenEXR file: ") + e.what());
  }
  if (rc != TINYEXR_SUCCESS) {
    return makeError(path, "cannot decode the OpenEXR file: " + tinyexrReason(err));
  }
  exr.imageLoaded = true;
  const EXRImage& image = exr.image;
  if (image.width != w || image.height != h) {
    return makeError(path, "the decoded image is " + sizeText(image.width, image.height) +
                               ", its header says " + sizeText(w, h));
  }
  // RGBA floats, as fromFloats reads them; tiles are placed by their offsets, clipped to the image.
  std::vector<float> rgba(size_t(w) * size_t(h) * 4, 0.0f);
  auto put = [&](const unsigned char* const* channels, size_t src, long long x, long long y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    for (int k = 0; k < 3; ++k) {
      rgba[4 * (size_t(y) * size_t(w) + size_t(x)) + size_t(k)] =
          reinterpret_cast<const float*>(channels[rgb[k]])[src];
    }
  };
  if (header.tiled) {
    if (!image.tiles) return makeError(path, "the tiled OpenEXR file has no tiles");
    for (int t = 0; t < image.num_tiles; ++t) {
      const EXRTile& tile = image.tiles[t];
      if (tile.width > header.tile_size_x || tile.height > header.tile_size_y || !tile.images) {
        return makeError(path, "OpenEXR tile " + std::to_string(t) + " is larger than the tile size");
      }
      for (int j = 0; j < tile.height; ++j) {
        for (int i = 0; i < tile.width; ++i) {
          put(tile.images, size_t(j) * size_t(header.tile_size_x) + size_t(i),
              (long long)tile.offset_x * header.tile_size_x + i,
              (long long)tile.offset_y * header.tile_size_y + j);
        }
      }
    }
  } else {
    if (!image.images) return makeError(path, "the OpenEXR file has no image data");
    for (long long y = 0; y < h; ++y) {
      for (long long x = 0; x < w; ++x) put(image.images, size_t(y * w + x), x, y);
    }
  }
  return fromFloats(path, rgba.data(), int(w), int(h), 4);
}

Result<std::vector<unsigned char>> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(path, "cannot open file");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (in.bad()) return makeError(path, "cannot read file");
  if (bytes.size() > size_t(INT_MAX)) return makeError(path, "files of 2 GiB or more are not read");
  return bytes;
}

// Builds a CDF over `weights` (each > 0 or all zero is not allowed here): out[0] = 0,
// out[k] = sum_{j<k} w_j / total, out[n] = 1 exactly; accumulated in double, stored as float.
void appendCdf(const std::vector<double>& weights, std::vector<float>& out) {
  double total = 0.0;
  for (double w : weights) total += w;
  CURTAIN_CHECK(total > 0.0 && std::isfinite(total));
  const size_t first = out.size();
  double sum = 0.0;
  out.push_back(0.0f);
  for (size_t k = 0; k + 1 < weights.size(); ++k) {
    sum += weights[k];
    out.push_back(float(sum / total));
  }
  out.push_back(1.0f);
  for (size_t k = first; k + 1 < out.size(); ++k) {
    CURTAIN_CHECK_LT(out[k], out[k + 1]);  // the floor keeps every step above float resolution
  }
}

// The average over each texel's cell of the bilinear interpolant of `lum` (u wrapping, v clamped):
// per axis 1/8 of each neighbour and 3/4 of the texel itself.
std::vector<double> texelAverages(const std::vector<double>& lum, uint32_t W, uint32_t H) {
  const double k[3] = {0.125, 0.75, 0.125};
  std::vector<double> out(lum.size(), 0.0);
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      double sum = 0.0;
      for (int dy = -1; dy <= 1; ++dy) {
        const uint32_t yy = uint32_t(std::clamp(int64_t(y) + dy, int64_t(0), int64_t(H) - 1));
        for (int dx = -1; dx <= 1; ++dx) {
          const uint32_t xx = (x + W + uint32_t(dx + 1) - 1u) % W;
          sum += k[dy + 1] * k[dx + 1] * lum[size_t(yy) * W + xx];
        }
      }
      out[size_t(y) * W + x] = sum;
    }
  }
  return out;
}

// Placeholder buffers: Vulkan cannot bind an empty buffer.
EnvironmentGpuData placeholder(uint32_t kind, glm::vec3 radiance) {
  EnvironmentGpuData d;
  d.params.kind = kind;
  d.params.radiance = radiance;
  d.texels = {glm::vec3(0.0f)};
  d.cdf = {0.0f, 1.0f};
  return d;
}

}  // namespace

Result<EnvironmentMap> loadEnvironmentMap(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) return makeError(path, "is a folder, not a file");
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".hdr" && ext != ".exr") {
    return makeError(path, "unsupported environment map extension '" + ext +
                               "' (use .hdr or .exr)");
  }
  Result<std::vector<unsigned char>> bytes = readBytes(path);
  if (!bytes) return bytes.error();
  return decodeEnvironmentMap(bytes.value(), ext == ".exr", path);
}

Result<EnvironmentMap> decodeEnvironmentMap(const std::vector<unsigned char>& bytes, bool exr,
                                            const std::string& name) {
  return exr ? decodeExr(bytes, name) : decodeHdr(bytes, name);
}

EnvironmentGpuData makeEnvironmentGpuData(const EnvironmentMap& map, glm::vec3 scale,
                                          float rotationRadians) {
  const uint32_t W = map.width, H = map.height;
  CURTAIN_CHECK(W >= 1 && H >= 1 && W <= kEnvironmentMaxWidth && H <= kEnvironmentMaxHeight);
  CURTAIN_CHECK_EQ(map.texels.size(), size_t(W) * H);
  for (int c = 0; c < 3; ++c) CURTAIN_CHECK(std::isfinite(scale[c]) && scale[c] >= 0.0f);
  CURTAIN_CHECK(std::isfinite(rotationRadians));

  // Luminance of scale * texel; a map that is black everywhere is sampled as luminance 1.
  std::vector<double> lum(map.texels.size());
  double anyLight = 0.0;
  for (size_t i = 0; i < lum.size(); ++i) {
    const glm::vec3& t = map.texels[i];
    CURTAIN_CHECK(t.r >= 0.0f && t.g >= 0.0f && t.b >= 0.0f);
    lum[i] = environmentLuminance(glm::dvec3(scale) * glm::dvec3(t));
    anyLight += lum[i];
  }
  if (!(anyLight > 0.0)) std::fill(lum.begin(), lum.end(), 1.0);
  lum = texelAverages(lum, W, H);

  const double floor = double(gpu::ENV_PDF_FLOOR);
  std::vector<double> rowWeight(H);
  std::vector<float> conditional;
  conditional.reserve(size_t(H) * (W + 1));
  std::vector<double> texelWeight(W);
  for (uint32_t y = 0; y < H; ++y) {
    double rowSum = 0.0;
    for (uint32_t x = 0; x < W; ++x) rowSum += lum[size_t(y) * W + x];
    const double rowMean = rowSum / W;
    for (uint32_t x = 0; x < W; ++x) {
      texelWeight[x] = rowSum > 0.0 ? lum[size_t(y) * W + x] + floor * rowMean : 1.0;
    }
    appendCdf(texelWeight, conditional);
    rowWeight[y] = std::sin(std::numbers::pi * (y + 0.5) / H) * rowSum;
  }
  double meanRow = 0.0;
  for (double s : rowWeight) meanRow += s;
  meanRow /= H;
  for (double& s : rowWeight) s += floor * meanRow;

  EnvironmentGpuData d;
  d.params.kind = gpu::ENV_MAP;
  d.params.width = W;
  d.params.height = H;
  // Reduced to [-pi, pi] so that the shader's u + rotation / (2 pi) keeps float precision.
  d.params.rotationRadians = float(std::remainder(double(rotationRadians), 2.0 * std::numbers::pi));
  d.params.radiance = scale;
  d.texels = map.texels;
  d.cdf.reserve(H + 1 + conditional.size());
  appendCdf(rowWeight, d.cdf);
  d.cdf.insert(d.cdf.end(), conditional.begin(), conditional.end());
  CURTAIN_CHECK_EQ(d.cdf.size(), size_t(H + 1) + size_t(H) * (W + 1));
  return d;
}

EnvironmentGpuData makeConstantEnvironmentGpuData(glm::vec3 radiance) {
  for (int c = 0; c < 3; ++c) CURTAIN_CHECK(std::isfinite(radiance[c]) && radiance[c] >= 0.0f);
  return placeholder(gpu::ENV_CONSTANT, radiance);
}

EnvironmentGpuData makeNoEnvironmentGpuData() {
  return placeholder(gpu::ENV_NONE, glm::vec3(0.0f));
}

}  // namespace curtain
