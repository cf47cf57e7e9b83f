// Reading glTF 2.0 accessors into flat arrays (glTF 2.0 spec §3.6.2 "Accessors", §3.6.2.3 "Sparse
// Accessors"). tinygltf 2.7 parses accessors but neither bounds-checks them against their buffer
// views nor applies sparse substitution, so both happen here: a file whose accessor reads past its
// data is a Result error, never an out-of-bounds read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "../error.h"

namespace curtain {

// An accessor without a bufferView is all zeros (spec §3.6.2.3, before sparse substitution); its
// count * element size may be at most the larger of this and the bytes of all the file's buffers,
// so that a count no data backs (2^32 - 1) cannot size an allocation.
inline constexpr size_t kMaxUnbackedAccessorBytes = size_t(1) << 20;

// The accessor's elements as `components` floats each (VEC3: 3), densely packed. Integer component
// types are converted to float, divided to [0, 1] or [-1, 1] when the accessor is `normalized`
// (spec §3.11 "Animations" table of normalised integers, also used by KHR_mesh_quantization).
// `file` prefixes messages: "Box.gltf: accessor 3: has type VEC2, expected VEC3".
Result<std::vector<float>> readAccessorFloats(const tinygltf::Model& model, int accessor,
                                              int components, const std::string& file);

// An index accessor: SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (spec §3.7.2.1).
Result<std::vector<uint32_t>> readAccessorIndices(const tinygltf::Model& model, int accessor,
                                                  const std::string& file);

// The element count of an accessor (for non-indexed primitives), 0 when the index is invalid.
size_t accessorCount(const tinygltf::Model& model, int accessor);

}  // namespace curtain
