// --bvh-cache DIR (core/bvh_cache.h): a second task reads the tree the first one built, and an
// entry that is corrupt, truncated, made for another scene or structurally unsound is refused
// with a message naming the file, rebuilt and rewritten, never trusted. `curtain info` takes the
// same path without a GPU, so most checks use it.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "support/test_support.h"

namespace curtain::test {
namespace {

namespace fs = std::filesystem;

std::string scene(const std::string& name) { return (sourceDir() / "scenes" / name).string(); }
fs::path dirFor(const std::string& test) {
  fs::path d = outputDir("cli_bvh_cache") / test;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void writeFile(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// The one entry in a cache folder.
fs::path onlyEntry(const fs::path& dir) {
  fs::path found;
  int n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    found = e.path();
    ++n;
  }
  EXPECT_EQ(n, 1) << dir;
  return found;
}

// `curtain info`'s "bvh: ..." line without its "built in" time.
std::string bvhLine(const RunResult& r) {
  const size_t at = r.output.find("\nbvh: ");
  if (at == std::string::npos) return "no bvh line in:\n" + r.output;
  const std::string line = r.output.substr(at + 1, r.output.find('\n', at + 1) - at - 1);
  return line.substr(0, line.find(", built in"));
}

RunResult info(const std::string& sceneName, const fs::path& cache) {
  RunResult r = runCurtain("info " + scene(sceneName) + " --bvh-cache " + cache.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return r;
}

// 64-bit FNV-1a, as bvh_cache.cpp checksums the payload.
uint64_t fnv1a(const char* p, size_t n) {
  uint64_t h = 14695981039346656037ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= 1099511628211ull;
  }
  return h;
}
// The entry's layout (bvh_cache.cpp Header): the payload checksum at byte 64, the payload (the
// nodes first, 32 bytes each, leftOrFirst at byte 12 of a node) from byte 136.
constexpr size_t kPayloadHashOffset = 64;
constexpr size_t kHeaderBytes = 136;

TEST(BvhCache, SecondRenderReadsTheTreeAndMakesTheSameImage) {
  const fs::path dir = dirFor("render");
  auto render = [&](const std::string& stem) {
    RunResult r =
        runCurtain("render " + scene("soft_shadows.json") + " --size 16x16 --spp 1 -o " +
                   (dir / (stem + ".png")).string() + " --stats " +
                   (dir / (stem + ".json")).string() + " --bvh-cache " + (dir / "cache").string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return r;
  };
  RunResult first = render("first");
  EXPECT_NE(first.output.find("curtain: BVH cache stored: "), std::string::npos) << first.output;
  RunResult second = render("second");
  EXPECT_NE(second.output.find("curtain: BVH cache hit: "), std::string::npos) << second.output;
  EXPECT_EQ(readFile(dir / "first.png"), readFile(dir / "second.png"));
  const nlohmann::json a = nlohmann::json::parse(readFile(dir / "first.json")).at("bvh");
  const nlohmann::json b = nlohmann::json::parse(readFile(dir / "second.json")).at("bvh");
  EXPECT_EQ(a.at("cache"), "stored");
  EXPECT_EQ(b.at("cache"), "hit");
  EXPECT_EQ(a.at("nodes"), b.at("nodes"));
  EXPECT_EQ(a.at("sah_cost"), b.at("sah_cost"));
}

TEST(BvhCache, BadEntriesAreRefusedRebuiltAndRewritten) {
  const fs::path cache = dirFor("bad") / "cache";
  const RunResult stored = info("glossy.json", cache);
  EXPECT_NE(stored.output.find("curtain: BVH cache stored: "), std::string::npos) << stored.output;
  const std::string tree = bvhLine(stored);
  const fs::path entry = onlyEntry(cache);
  const std::string good = readFile(entry);
  ASSERT_GT(good.size(), kHeaderBytes + 64);

  auto expectRefused = [&](const std::string& bytes, const std::string& why) {
    writeFile(entry, bytes);
    RunResult r = info("glossy.json", cache);
    EXPECT_NE(
        r.output.find("curtain: warning: " + entry.string() + ": BVH cache entry refused: " + why),
        std::string::npos)
        << "expected '" << why << "' in:\n"
        << r.output;
    EXPECT_NE(r.output.find("curtain: BVH cache rebuilt: "), std::string::npos) << r.output;
    EXPECT_EQ(bvhLine(r), tree);       // the rebuilt tree, not the bad one
    EXPECT_EQ(readFile(entry), good);  // rewritten
    RunResult again = info("glossy.json", cache);
    EXPECT_NE(again.output.find("curtain: BVH cache hit: "), std::string::npos) << again.output;
  };
  std::string flipped = good;
  flipped[kHeaderBytes + 40] ^= 0x10;  // a bit of node 1
  expectRefused(flipped, "checksum mismatch (corrupt); rebuilt");
  expectRefused(good.substr(0, good.size() - 7), "truncated (");
  expectRefused(good.substr(0, 20), "truncated (20 bytes)");
  expectRefused(
      "not a tree at all, but long enough to hold a header................................"
      "..............................................................",
      "not a Curtain BVH cache entry");
  // A consistent checksum over an unsound tree: node 0's children point past the end.
  std::string unsound = good;
  const uint32_t farChild = 0xFFFFFFF0u;
  std::memcpy(&unsound[kHeaderBytes + 12], &farChild, 4);
  const uint64_t sum = fnv1a(unsound.data() + kHeaderBytes, unsound.size() - kHeaderBytes);
  std::memcpy(&unsound[kPayloadHashOffset], &sum, 8);
  expectRefused(unsound, "unsound tree: node 0 has children out of range");
}

TEST(BvhCache, AnotherScenesEntryUnderThisNameIsRefused) {
  const fs::path cache = dirFor("other") / "cache";
  info("glossy.json", cache);
  const fs::path glossy = onlyEntry(cache);
  const fs::path otherCache = dirFor("other_scene") / "cache";
  info("soft_shadows.json", otherCache);
  const fs::path soft = onlyEntry(otherCache);
  EXPECT_NE(glossy.filename(), soft.filename());
  fs::copy_file(glossy, soft, fs::copy_options::overwrite_existing);
  RunResult r = info("soft_shadows.json", otherCache);
  EXPECT_NE(r.output.find(soft.string() + ": BVH cache entry refused: made for another scene, "
                                          "geometry or build options; rebuilt"),
            std::string::npos)
      << r.output;
}

TEST(BvhCache, AnUnwritableCacheWarnsAndStillRenders) {
  const fs::path dir = dirFor("unwritable");
  writeFile(dir / "a_file", "x");
  RunResult r = runCurtain("info " + scene("glossy.json") + " --bvh-cache " +
                           (dir / "a_file" / "cache").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("curtain: warning: BVH cache: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("curtain: BVH cache not stored: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nbvh: "), std::string::npos) << r.output;
}

}  // namespace
}  // namespace curtain::test
