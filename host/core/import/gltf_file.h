// The bytes of a .gltf or .glb checked before tinygltf 2.7 parses them, and the file callbacks it
// reads external buffers and images through. tinygltf trusts several things a hostile file can
// break: a GLB whose BIN chunk header is counted out of its length (it reads 8 bytes past the
// data), a buffer with byteLength 0 (std::out_of_range from vector::at), nesting deep enough for
// its recursive value conversion to exhaust the stack, and a uri naming a folder (its
// ifstream-based reader allocates the folder's bogus size: std::bad_alloc). Each is refused here
// with a message naming the file; readGltfModel also turns any exception tinygltf throws into an
// Error, so no library failure ends the process.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "../error.h"

namespace curtain {

// A .glb starts with the magic "glTF" (glTF 2.0 §4.4.2); decided by content, not by the extension.
bool isGlb(const std::vector<unsigned char>& bytes);

// The GLB container (glTF 2.0 §4.4: header, JSON chunk, optional BIN chunk, every length inside
// the file) and the JSON document: at most kMaxJsonDepth deep (json_document.h), every buffer's
// byteLength an integer >= 1 (§5.10, "minimum: 1"), and a GLB's buffer 0 without a uri no longer
// than its BIN chunk. Messages: "<file>: malformed glTF: <reason>".
Status checkGltfBytes(const std::vector<unsigned char>& bytes, const std::string& file);

// File callbacks for tinygltf: paths are used as written (no shell-style expansion), only regular
// files exist, and a file is read with its errors reported (never std::bad_alloc).
tinygltf::FsCallbacks gltfFileCallbacks();

}  // namespace curtain
