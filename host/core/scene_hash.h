// The content hash of a loaded scene (docs/scale_out.md): what a partial render records so that
// `curtain merge` refuses partials of different scenes. It hashes the Scene model after loading
// and after the command line's changes to it (--env, --time), not the file bytes: every file a
// scene pulls in (glTF buffers and images, OBJ materials, environment maps, height fields) ends
// up in the model, and two paths to the same content hash the same. Names, warnings and the
// source path are left out; everything the renderer reads is in.
#pragma once

#include <cstdint>
#include <string>

#include "scene.h"

namespace curtain {

// 64-bit FNV-1a (Fowler, Noll, Vo) over the model's fields in a fixed order, each vector
// preceded by its length. Floats are hashed by their bits (so -0 and 0 differ).
uint64_t sceneContentHash(const Scene& scene);

// The hash as 16 lower-case hex digits.
std::string hashHex(uint64_t hash);

}  // namespace curtain
