#include "bvh_cache.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

#include "fnv1a.h"
#include "primitives/primitive_kind.h"

namespace curtain {

namespace {

constexpr char kMagic[8] = {'C', 'U', 'R', 'T', 'B', 'V', 'H', '1'};
constexpr uint32_t kFormatVersion = 1;
constexpr uint32_t kEndianMark = 0x01020304u;  // read back on another byte order: refused

// Fixed-size file header; every field a multiple of 4 bytes, no implicit padding.
struct Header {
  char magic[8];
  uint32_t formatVersion;
  uint32_t endianMark;
  uint64_t key;
  uint64_t optionsHash;
  uint64_t geometryHash;
  uint64_t nodeCount;
  uint64_t primRefCount;
  uint64_t priorityCount;
  uint64_t payloadHash;
  // BvhStats of the build, buildSeconds left out.
  uint64_t statNodes, statLeaves, statPrimitives, statReferences;
  uint32_t statMaxDepth, statMinLeaf, statMaxLeaf, pad0;
  double statSahCost, statMeanLeaf;
};
static_assert(sizeof(Header) == 136, "Header has no implicit padding");
static_assert(sizeof(BvhNode) == 32);

uint64_t optionsHash(const BvhBuildOptions& o) {
  Fnv1a64 f;
  f.pod(o.binCount);
  f.pod(o.maxLeafSize);
  f.pod(o.traversalCost);
  f.pod(o.maxDepth);
  f.pod(o.spatialSplitBudget);
  f.pod(o.spatialSplitOverlap);  // threads left out: the tree is the same for every count
  return f.value();
}

// The geometry's shape: what changes the tree for one scene (its content is the caller's key).
uint64_t geometryHash(const GpuGeometry& g) {
  Fnv1a64 f;
  for (const PrimitiveKindOps& kind : primitiveKinds()) {
    f.pod(kind.kind);
    f.pod(uint64_t(kind.count(g)));
  }
  f.pod(g.shutterOpen);
  f.pod(g.shutterClose);
  return f.value();
}

uint64_t payloadHash(const Bvh& b) {
  Fnv1a64 f;
  f.bytes(b.nodes.data(), b.nodes.size() * sizeof(BvhNode));
  f.bytes(b.primRefs.data(), b.primRefs.size() * sizeof(uint32_t));
  f.bytes(b.occlusionPriority.data(), b.occlusionPriority.size() * sizeof(float));
  return f.value();
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The structure checks of bvh_cache.h; "" when the tree is sound for `g`.
std::string structureProblem(const Bvh& b, const GpuGeometry& g) {
  if (b.nodes.empty()) return "no nodes";
  if (b.occlusionPriority.size() != b.nodes.size())
    return "occlusion priorities do not match the nodes";
  std::vector<uint32_t> depth(b.nodes.size(), 0);
  for (size_t i = 0; i < b.nodes.size(); ++i) {
    const BvhNode& n = b.nodes[i];
    if (!finite(n.boundsMin) || !finite(n.boundsMax))
      return "node " + std::to_string(i) + " has non-finite bounds";
    if (depth[i] > gpu::BVH_MAX_DEPTH)
      return "node " + std::to_string(i) + " is deeper than the traversal allows";
    if (n.primCount == 0) {
      // Children come after their parent, so the walk cannot cycle.
      if (n.leftOrFirst <= i || uint64_t(n.leftOrFirst) + 1 >= b.nodes.size()) {
        return "node " + std::to_string(i) + " has children out of range";
      }
      depth[n.leftOrFirst] = depth[n.leftOrFirst + 1] = depth[i] + 1;
    } else if (uint64_t(n.leftOrFirst) + n.primCount > b.primRefs.size()) {
      return "leaf " + std::to_string(i) + " has references out of range";
    }
  }
  const std::span<const PrimitiveKindOps> kinds = primitiveKinds();
  std::vector<std::vector<bool>> seen(kinds.size());
  for (size_t k = 0; k < kinds.size(); ++k) seen[k].assign(kinds[k].count(g), false);
  for (uint32_t ref : b.primRefs) {
    const uint32_t kind = ref >> gpu::PRIM_KIND_SHIFT, index = ref & gpu::PRIM_INDEX_MASK;
    if (kind >= kinds.size() || index >= seen[kind].size()) {
      return "reference " + std::to_string(ref) + " names no primitive of the scene";
    }
    seen[kind][index] = true;
  }
  for (size_t k = 0; k < kinds.size(); ++k) {
    for (uint32_t i = 0; i < seen[k].size(); ++i) {
      if (!seen[k][i] && kinds[k].inTree(g, i)) {
        return std::string(kinds[k].name) + " " + std::to_string(i) + " is in no leaf";
      }
    }
  }
  return "";
}

// The entry's tree, or why it is refused.
Result<Bvh> readEntry(const std::filesystem::path& file, const GpuGeometry& g, uint64_t key,
                      uint64_t optHash, uint64_t geoHash) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{"cannot open"};
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  Header h;
  if (bytes.size() < sizeof(Header))
    return Error{"truncated (" + std::to_string(bytes.size()) + " bytes)"};
  std::memcpy(&h, bytes.data(), sizeof(Header));
  if (std::memcmp(h.magic, kMagic, sizeof(kMagic)) != 0)
    return Error{"not a Curtain BVH cache entry"};
  if (h.formatVersion != kFormatVersion || h.endianMark != kEndianMark) {
    return Error{"format " + std::to_string(h.formatVersion) + " or byte order not this build's"};
  }
  if (h.key != key || h.optionsHash != optHash || h.geometryHash != geoHash) {
    return Error{"made for another scene, geometry or build options"};
  }
  const uint64_t limit = bytes.size();
  if (h.nodeCount > limit / sizeof(BvhNode) || h.primRefCount > limit / 4 ||
      h.priorityCount > limit / 4) {
    return Error{"sizes in the header exceed the file"};
  }
  const uint64_t expected =
      sizeof(Header) + h.nodeCount * sizeof(BvhNode) + h.primRefCount * 4 + h.priorityCount * 4;
  if (expected != bytes.size()) {
    return Error{(bytes.size() < expected ? "truncated (" : "too long (") +
                 std::to_string(bytes.size()) + " bytes, the header says " +
                 std::to_string(expected) + ")"};
  }
  Bvh b;
  b.nodes.resize(h.nodeCount);
  b.primRefs.resize(h.primRefCount);
  b.occlusionPriority.resize(h.priorityCount);
  const char* p = bytes.data() + sizeof(Header);
  std::memcpy(b.nodes.data(), p, b.nodes.size() * sizeof(BvhNode));
  p += b.nodes.size() * sizeof(BvhNode);
  std::memcpy(b.primRefs.data(), p, b.primRefs.size() * 4);
  p += b.primRefs.size() * 4;
  std::memcpy(b.occlusionPriority.data(), p, b.occlusionPriority.size() * 4);
  if (payloadHash(b) != h.payloadHash) return Error{"checksum mismatch (corrupt)"};
  if (std::string why = structureProblem(b, g); !why.empty()) return Error{"unsound tree: " + why};
  b.stats.nodeCount = h.statNodes;
  b.stats.leafCount = h.statLeaves;
  b.stats.primitiveCount = h.statPrimitives;
  b.stats.referenceCount = h.statReferences;
  b.stats.maxDepth = h.statMaxDepth;
  b.stats.minLeafSize = h.statMinLeaf;
  b.stats.maxLeafSize = h.statMaxLeaf;
  b.stats.sahCost = h.statSahCost;
  b.stats.meanLeafSize = h.statMeanLeaf;
  return b;
}

Status writeEntry(const std::filesystem::path& file, const Bvh& b, uint64_t key, uint64_t optHash,
                  uint64_t geoHash) {
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof(kMagic));
  h.formatVersion = kFormatVersion;
  h.endianMark = kEndianMark;
  h.key = key;
  h.optionsHash = optHash;
  h.geometryHash = geoHash;
  h.nodeCount = b.nodes.size();
  h.primRefCount = b.primRefs.size();
  h.priorityCount = b.occlusionPriority.size();
  h.payloadHash = payloadHash(b);
  h.statNodes = b.stats.nodeCount;
  h.statLeaves = b.stats.leafCount;
  h.statPrimitives = b.stats.primitiveCount;
  h.statReferences = b.stats.referenceCount;
  h.statMaxDepth = b.stats.maxDepth;
  h.statMinLeaf = b.stats.minLeafSize;
  h.statMaxLeaf = b.stats.maxLeafSize;
  h.statSahCost = b.stats.sahCost;
  h.statMeanLeaf = b.stats.meanLeafSize;
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  // Another task may write the same entry at once: each writes its own temporary, the renames
  // replace one complete file by another.
  const std::filesystem::path temp = file.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return makeError(temp.string(), "cannot open for writing");
    out.write(reinterpret_cast<const char*>(&h), sizeof(h));
    out.write(reinterpret_cast<const char*>(b.nodes.data()),
              std::streamsize(b.nodes.size() * sizeof(BvhNode)));
    out.write(reinterpret_cast<const char*>(b.primRefs.data()),
              std::streamsize(b.primRefs.size() * 4));
    out.write(reinterpret_cast<const char*>(b.occlusionPriority.data()),
              std::streamsize(b.occlusionPriority.size() * 4));
    if (!out.flush()) {
      out.close();
      std::filesystem::remove(temp, ec);
      return makeError(temp.string(), "write failed");
    }
  }
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    return makeError(file.string(), "cannot rename the written entry into place");
  }
  return {};
}

}  // namespace

const char* bvhCacheStateName(BvhCacheOutcome::State s) {
  switch (s) {
    case BvhCacheOutcome::State::Hit:
      return "hit";
    case BvhCacheOutcome::State::Stored:
      return "stored";
    case BvhCacheOutcome::State::Rebuilt:
      return "rebuilt";
    case BvhCacheOutcome::State::NotStored:
      return "not stored";
    default:
      return "off";
  }
}

std::filesystem::path bvhCacheFile(const GpuGeometry& g, const BvhBuildOptions& o,
                                   const std::string& cacheDir, uint64_t key) {
  Fnv1a64 f;
  f.pod(key);
  f.pod(optionsHash(o));
  f.pod(geometryHash(g));
  char name[32];
  std::snprintf(name, sizeof(name), "%016llx.bvh", static_cast<unsigned long long>(f.value()));
  return std::filesystem::path(cacheDir) / name;
}

Result<Bvh> loadOrBuildBvh(const GpuGeometry& g, const BvhBuildOptions& o,
                           const std::string& cacheDir, uint64_t key, BvhCacheOutcome* outcome) {
  BvhCacheOutcome local;
  BvhCacheOutcome& out = outcome ? *outcome : local;
  out = BvhCacheOutcome{};
  if (cacheDir.empty()) return buildBinnedSahBvh(g, o);
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const uint64_t optHash = optionsHash(o), geoHash = geometryHash(g);
  const std::filesystem::path file = bvhCacheFile(g, o, cacheDir, key);
  out.file = file.string();
  std::error_code ec;
  const bool present = std::filesystem::exists(file, ec);
  if (present) {
    Result<Bvh> cached = readEntry(file, g, key, optHash, geoHash);
    if (cached.ok()) {
      out.state = BvhCacheOutcome::State::Hit;
      out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      cached->stats.buildSeconds = out.seconds;
      return cached;
    }
    out.message =
        file.string() + ": BVH cache entry refused: " + cached.error().message + "; rebuilt";
  }
  Result<Bvh> built = buildBinnedSahBvh(g, o);
  if (!built.ok()) return built;
  Status st = writeEntry(file, built.value(), key, optHash, geoHash);
  if (!st.ok()) {
    out.state = BvhCacheOutcome::State::NotStored;
    out.message =
        (out.message.empty() ? "" : out.message + "; ") + "BVH cache: " + st.error().message;
  } else {
    out.state = present ? BvhCacheOutcome::State::Rebuilt : BvhCacheOutcome::State::Stored;
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return built;
}

}  // namespace curtain
