// A folder of built BVHs (`--bvh-cache DIR`, docs/scale_out.md "BVH cache"), so that the many
// short tasks of a split render on shared storage build a scene's tree once. An entry is keyed
// by the caller's key (the scene's content hash, core/scene_hash.h), the build options and the
// geometry's shape (the count of each primitive kind, whether instancing is on, the shutter).
//
// An entry is trusted only after every check passes: magic, format version, the three keys, a
// 64-bit FNV-1a checksum of the payload, the sizes against the file's length, and the tree's
// structure against the geometry (children and leaf ranges in bounds, children after their
// parent, depth within gpu::BVH_MAX_DEPTH, every primitive reference of an existing primitive and
// every in-tree primitive referenced, finite bounds). A file that fails is refused with a message
// naming it and the check, the tree is rebuilt and the entry rewritten. Entries are written to a
// temporary file and renamed, so a reader never sees a half-written entry.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "bvh.h"
#include "error.h"
#include "gpu_geometry.h"

namespace curtain {

struct BvhCacheOutcome {
  enum class State { Off, Hit, Stored, Rebuilt, NotStored };
  State state = State::Off;
  std::string file;      // the entry's path ("" when the cache is off)
  std::string message;   // why an entry was refused (Rebuilt) or could not be written (NotStored)
  double seconds = 0.0;  // reading the entry (Hit) or building and writing it
};
const char* bvhCacheStateName(BvhCacheOutcome::State state);  // "off", "hit", "stored", ...

// buildBinnedSahBvh(geometry, options) when cacheDir is empty; else the cached tree when its
// entry passes every check, or a new build, stored. On a hit the tree's stats are the stored
// build's, except buildSeconds, which is the time the read took. Errors are the build's only: a
// cache that cannot be read or written never fails the render (outcome says why).
Result<Bvh> loadOrBuildBvh(const GpuGeometry& geometry, const BvhBuildOptions& options,
                           const std::string& cacheDir, uint64_t key,
                           BvhCacheOutcome* outcome = nullptr);

// The entry's path for these inputs.
std::filesystem::path bvhCacheFile(const GpuGeometry& geometry, const BvhBuildOptions& options,
                                   const std::string& cacheDir, uint64_t key);

}  // namespace curtain
