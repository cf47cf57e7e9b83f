// Image dimensions checked before a decoder allocates for them. stb_image and tinyexr size their
// output (and stb its inflate buffer) from the header's width and height before reading a pixel,
// so a 70-byte PNG that claims 65536 x 65536 would ask for 16 GiB. Every decode in host/core
// first passes its header through checkImageDimensions: a per-side limit (the caller's: the GPU
// texture, environment or height-field limit) and a bound from the encoded size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "../error.h"

namespace curtain {

// The most pixels one encoded byte can expand to in the formats stb_image and tinyexr read:
// Softimage PIC's run packets (4 bytes for up to 65535 pixels) are the densest; deflate (PNG,
// EXR ZIP) stops at 1032:1 (RFC 1951: a 258-byte match in 2 bits), 8256 one-bit PNG pixels; a
// JPEG block needs at least one bit per component (512 grey pixels per byte); GIF's LZW, TGA,
// PSD and Radiance run lengths pack fewer.
inline constexpr uint64_t kMaxPixelsPerEncodedByte = 16384;

// Width and height 1 .. maxWidth x maxHeight, and width * height <= kMaxPixelsPerEncodedByte *
// encodedBytes. Messages: "<where>: the image is 65536 x 65536 texels, over the limit of
// 16384 x 16384" and "<where>: the header claims 16384 x 16384 texels, more than the file's
// 70 bytes can encode (at most 1146880 texels)".
Status checkImageDimensions(int64_t width, int64_t height, size_t encodedBytes, uint32_t maxWidth,
                            uint32_t maxHeight, const std::string& where);

// A PNG or JPEG file (by its signature; anything else is "<where>: not a PNG or JPEG file") whose
// dimensions, from its header alone (stbi_info_from_memory), pass checkImageDimensions.
// "<where>: <stb_image's reason>" when it cannot read the header. A JPEG's Huffman tables are
// checked first (at most 256 codes each), and a PNG's chunk lengths against the file: stb_image
// 2.27 does neither.
Status checkStbImageHeader(const unsigned char* bytes, size_t size, uint32_t maxWidth,
                           uint32_t maxHeight, const std::string& where);

}  // namespace curtain
