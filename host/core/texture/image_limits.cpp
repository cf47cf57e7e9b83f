#include "image_limits.h"

#include <stb_image.h>

#include <algorithm>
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

namespace {

// stb_image (2.27, Debian 12) builds a JPEG Huffman table from 16 code counts without checking
// that they sum to at most 256 (ITU T.81 B.2.4.2: one code per byte value), and writes past the
// table when they do not. Every DHT segment of the file (progressive files have them between
// scans too) is checked here first. Markers are found as T.81 B.1.1.2 lays them out: FF then a
// code; FF 00 (a stuffed byte), FF FF (fill), RSTn, SOI and TEM stand alone.
Status checkJpegHuffmanTables(const unsigned char* b, size_t size, const std::string& where) {
  size_t p = 2;  // after SOI
  while (p + 4 <= size) {
    if (b[p] != 0xFF) {
      ++p;
      continue;
    }
    const unsigned m = b[p + 1];
    if (m == 0xFF) {
      ++p;
      continue;
    }
    if (m == 0x00 || m == 0x01 || m == 0xD8 || (m >= 0xD0 && m <= 0xD7)) {
      p += 2;
      continue;
    }
    if (m == 0xD9) break;  // EOI
    const size_t length = (size_t(b[p + 2]) << 8) | b[p + 3];
    const size_t end = std::min(size, p + 2 + length);
    if (m == 0xC4) {
      // stb reads a table that starts inside the segment even when it runs past its end.
      for (size_t t = p + 4; t < end;) {
        size_t codes = 0;
        for (size_t i = 1; i <= 16 && t + i < size; ++i) codes += b[t + i];
        if (codes > 256) {
          return makeError(where, "a JPEG Huffman table at byte " + std::to_string(t) + " has " +
                                      std::to_string(codes) + " codes (at most 256)");
        }
        t += 17 + codes;
      }
    }
    p += 2 + std::max<size_t>(length, 2);
  }
  return {};
}

// stb_image sizes its IDAT buffer by a chunk's length before reading the chunk (realloc of up to
// 2 GiB for a few bytes), so every chunk's length is checked against the file first (PNG spec
// 5.3: length, type, data, CRC).
Status checkPngChunks(const unsigned char* b, size_t size, const std::string& where) {
  for (size_t p = 8; p + 8 <= size;) {
    const uint64_t length = (uint64_t(b[p]) << 24) | (uint64_t(b[p + 1]) << 16) |
                            (uint64_t(b[p + 2]) << 8) | b[p + 3];
    const std::string type(reinterpret_cast<const char*>(b + p + 4), 4);
    if (length + 12 > size - p) {
      return makeError(where, "PNG chunk at byte " + std::to_string(p) + " claims " +
                                  std::to_string(length) + " bytes, the file has " +
                                  std::to_string(size - p) + " left");
    }
    if (type == "IEND") break;
    p += size_t(length) + 12;
  }
  return {};
}

}  // namespace

Status checkStbImageHeader(const unsigned char* bytes, size_t size, uint32_t maxWidth,
                           uint32_t maxHeight, const std::string& where) {
  if (size > size_t(INT_MAX)) return makeError(where, "image files of 2 GiB or more are not read");
  // Only PNG and JPEG reach stb_image: its other readers are not needed and not all are safe
  // (the PNM header parser overflows a signed int on a long number).
  const bool png = size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0;
  const bool jpeg = size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
  if (!png && !jpeg) return makeError(where, "not a PNG or JPEG file");
  if (jpeg) CURTAIN_TRY(checkJpegHuffmanTables(bytes, size, where));
  if (png) CURTAIN_TRY(checkPngChunks(bytes, size, where));
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(bytes, int(size), &w, &h, &n)) {
    const char* why = stbi_failure_reason();
    return makeError(where, why ? why : "not an image stb_image can read");
  }
  return checkImageDimensions(w, h, size, maxWidth, maxHeight, where);
}

}  // namespace curtain
