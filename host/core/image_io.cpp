#include "image_io.h"

#include <stb_image.h>
#include <stb_image_write.h>
#include <tinyexr.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace curtain {

float linearToSrgb(float c) {
  if (!(c > 0.0f)) return 0.0f;  // also maps NaN to 0
  if (c >= 1.0f) return 1.0f;
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

uint8_t linearToSrgb8(float c) { return uint8_t(std::lround(linearToSrgb(c) * 255.0f)); }

static float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

std::vector<uint8_t> encodeSrgb8(const LinearImage& image) {
  std::vector<uint8_t> out(size_t(image.width) * image.height * 4);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    out[4 * i + 0] = linearToSrgb8(image.pixels[i].r);
    out[4 * i + 1] = linearToSrgb8(image.pixels[i].g);
    out[4 * i + 2] = linearToSrgb8(image.pixels[i].b);
    out[4 * i + 3] = 255;
  }
  return out;
}

Status writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
                const std::vector<uint8_t>& rgba8) {
  if (!stbi_write_png(path.c_str(), int(width), int(height), 4, rgba8.data(), int(width * 4))) {
    return makeError(path.string(), "cannot write PNG (does the folder exist and is it writable?)");
  }
  return {};
}

// Through SaveEXRImageToFile with the header's arrays held here: tinyexr 1.0.1's SaveEXR
// allocates its header's channel and pixel-type arrays and does not free them when the write
// fails (an unwritable path).
Status writeExr(const std::filesystem::path& path, const LinearImage& image) {
  const size_t pixels = image.pixels.size();
  // B, G, R: the channel order OpenEXR readers expect (alphabetical).
  std::vector<std::vector<float>> planes(3, std::vector<float>(pixels));
  for (size_t i = 0; i < pixels; ++i) {
    planes[0][i] = image.pixels[i].b;
    planes[1][i] = image.pixels[i].g;
    planes[2][i] = image.pixels[i].r;
  }
  std::vector<unsigned char*> planePointers;
  for (std::vector<float>& p : planes) {
    planePointers.push_back(reinterpret_cast<unsigned char*>(p.data()));
  }
  EXRImage exr;
  InitEXRImage(&exr);
  exr.num_channels = 3;
  exr.images = planePointers.data();
  exr.width = int(image.width);
  exr.height = int(image.height);
  EXRHeader header;
  InitEXRHeader(&header);
  std::vector<EXRChannelInfo> channels(3);
  std::vector<int> pixelTypes(3, TINYEXR_PIXELTYPE_FLOAT);
  const char* names[3] = {"B", "G", "R"};
  for (size_t c = 0; c < 3; ++c) {
    std::memset(&channels[c], 0, sizeof(EXRChannelInfo));
    std::strncpy(channels[c].name, names[c], sizeof(channels[c].name) - 1);
  }
  header.num_channels = 3;
  header.channels = channels.data();
  header.pixel_types = pixelTypes.data();
  header.requested_pixel_types = pixelTypes.data();  // 32-bit float: linear radiance as rendered
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;  // lossless
  const char* err = nullptr;
  int rc = SaveEXRImageToFile(&exr, &header, path.c_str(), &err);
  if (rc != TINYEXR_SUCCESS) {
    std::string why = err ? err : "unknown tinyexr error";
    if (err) FreeEXRErrorMessage(err);
    return makeError(path.string(), "cannot write EXR: " + why);
  }
  return {};
}

Status writePfm(const std::filesystem::path& path, const LinearImage& image) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) return makeError(path.string(), "cannot open for writing");
  // PFM: little-endian (negative scale), rows stored bottom to top.
  std::fprintf(f.get(), "PF\n%u %u\n-1.0\n", image.width, image.height);
  for (uint32_t y = image.height; y-- > 0;) {
    std::fwrite(&image.pixels[size_t(y) * image.width], sizeof(glm::vec3), image.width, f.get());
  }
  if (std::ferror(f.get())) return makeError(path.string(), "write failed");
  return {};
}

Status writeImage(const std::filesystem::path& path, const LinearImage& image) {
  std::string ext = path.extension().string();
  if (ext == ".png") return writePng(path, image.width, image.height, encodeSrgb8(image));
  if (ext == ".exr") return writeExr(path, image);
  if (ext == ".pfm") return writePfm(path, image);
  return makeError(path.string(), "unknown image extension '" + ext + "' (use .png, .exr or .pfm)");
}

Result<LinearImage> readExr(const std::filesystem::path& path) {
  float* data = nullptr;
  int w = 0, h = 0;
  const char* err = nullptr;
  if (LoadEXR(&data, &w, &h, path.c_str(), &err) != TINYEXR_SUCCESS) {
    std::string why = err ? err : "unknown tinyexr error";
    if (err) FreeEXRErrorMessage(err);
    return makeError(path.string(), "cannot read EXR: " + why);
  }
  LinearImage img{uint32_t(w), uint32_t(h), std::vector<glm::vec3>(size_t(w) * h)};
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    img.pixels[i] = glm::vec3(data[4 * i], data[4 * i + 1], data[4 * i + 2]);
  }
  std::free(data);
  return img;
}

Result<LinearImage> readPng(const std::filesystem::path& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
  if (!data) return makeError(path.string(), std::string("cannot read PNG: ") + stbi_failure_reason());
  LinearImage img{uint32_t(w), uint32_t(h), std::vector<glm::vec3>(size_t(w) * h)};
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    img.pixels[i] = glm::vec3(srgbToLinear(data[3 * i] / 255.0f), srgbToLinear(data[3 * i + 1] / 255.0f),
                              srgbToLinear(data[3 * i + 2] / 255.0f));
  }
  stbi_image_free(data);
  return img;
}

}  // namespace curtain
