#include "image_limits.h"

#include <stb_image.h>

#include <climits>
#include <cstring>

namespace curtain {

Status checkImageDimensions(int64_t width, int64_t height, size_t encodedBytes, uint32_t maxWidth,
                            uint32_t maxHeight, const std::string& where) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width < 1 || height < 1) return makeError(where, "the image has no texels (" + size + ")");
  if (width > int64_t(maxWidth) || height > int64_t(maxHeight)) {
    return makeError(where, "the image is " + size + " texels, over the limit of " +
                                std::to_string(maxWidth) + " x " + std::to_string(maxHeight));
  }
  const uint64_t most = kMaxPixelsPerEncodedByte * uint64_t(encodedBytes);
  if (uint64_t(width) * uint64_t(height) > most) {
    return makeError(where, "the header claims " + size + " texels, more than the file's " +
                                std::to_string(encodedBytes) + " bytes can encode (at most " +
                                std::to_string(most) + " texels)");
  }
  return {};
}

Status checkStbImageHeader(const unsigned char* bytes, size_t size, uint32_t maxWidth,
                           uint32_t maxHeight, const std::string& where) {
  if (size > size_t(INT_MAX)) return makeError(where, "image files of 2 GiB or more are not read");
  // Only PNG and JPEG reach stb_image: its other readers are not needed and not all are safe
  // (the PNM header parser overflows a signed int on a long number).
  const bool png = size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0;
  const bool jpeg = size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
  if (!png && !jpeg) return makeError(where, "not a PNG or JPEG file");
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(bytes, int(size), &w, &h, &n)) {
    const char* why = stbi_failure_reason();
    return makeError(where, why ? why : "not an image stb_image can read");
  }
  return checkImageDimensions(w, h, size, maxWidth, maxHeight, where);
}

}  // namespace curtain
