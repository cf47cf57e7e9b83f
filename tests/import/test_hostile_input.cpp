// Hostile input (issue 18): the six crashes found by mutating the shared and project scenes, each
// refused with its exact message (their inputs are kept in tests/fuzz/regressions), and counts
// that would size an allocation before the data behind them is checked: a glTF accessor of
// 2^32 - 1 elements, a 65536^2 texture, 10,000 instances of an 80,000-triangle mesh.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/environment/environment_map.h"
#include "core/import/gltf_importer.h"
#include "core/import/json_document.h"
#include "core/import/json_fields.h"
#include "core/import/scene_validation.h"
#include "core/scene_loader.h"
#include "core/texture/image_limits.h"
#include "import_test_files.h"
#include "support/test_support.h"

namespace curtain {
namespace {

std::filesystem::path regression(const std::string& relative) {
  return test::sourceDir() / "tests/fuzz/regressions" / relative;
}

// The message of a load that must fail, with the folder of `path` cut from its start.
std::string loadError(const std::filesystem::path& path) {
  Result<Scene> scene = loadScene(path);
  EXPECT_FALSE(scene.ok());
  if (scene.ok()) return "(loaded)";
  std::string m = scene.error().message;
  const std::string folder = path.parent_path().string() + "/";
  if (m.compare(0, folder.size(), folder) == 0) m = m.substr(folder.size());
  return m;
}

// 1. nlohmann throws out_of_range on a number beyond double's range; it was not caught.
TEST(HostileInput, JsonNumberBeyondDouble) {
  EXPECT_EQ(loadError(regression("json/number_1e999.json")),
            "number_1e999.json: malformed JSON: number overflow parsing '1e999'");
}

// 2. A value nested 100,000 deep: refused while parsing, before anything recurses over it.
TEST(HostileInput, JsonNestedTooDeep) {
  EXPECT_EQ(loadError(regression("json/nested_100000.json")),
            "nested_100000.json: JSON nested deeper than 128 levels (arrays and objects)");
  // At the limit it parses; one deeper it does not.
  const std::string atLimit = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(parseJsonDocument(atLimit, "t", false).ok());
  EXPECT_FALSE(parseJsonDocument("[" + atLimit + "]", "t", false).ok());
}

// describeJson quoted 40 characters of a full dump(): a stack overflow on a deep value. It now
// renders no more than it quotes, whatever the depth.
TEST(HostileInput, DescribeJsonOfDeepValueIsShort) {
  Json deep = 1;
  for (int i = 0; i < 100000; ++i) {
    Json wrapper = Json::array();
    wrapper.push_back(std::move(deep));
    deep = std::move(wrapper);
  }
  EXPECT_EQ(describeJson(deep), std::string(40, '[') + "...");
  EXPECT_EQ(describeJson(Json::parse(R"({"a": [1, 2], "b": "x"})")), R"({"a":[1,2],"b":"x"})");
  EXPECT_EQ(describeJson(Json(std::string(100, 'z'))), "\"" + std::string(39, 'z') + "...");
}

// 3. tinyobjloader only warns about an index past the vertices and passes it on.
TEST(HostileInput, ObjFaceIndexPastEnd) {
  EXPECT_EQ(loadError(regression("obj/face_index_past_end.obj")),
            "face_index_past_end.obj: shape '': face 1: vertex 400000 does not exist (the file has "
            "3, numbered from 1)");
}

TEST(HostileInput, ObjFaceIndexNegative) {
  // -999999 counts back from the 3 vertices read so far: vertex 3 + 1 - 999999 = -999995.
  EXPECT_EQ(loadError(regression("obj/face_index_negative.obj")),
            "face_index_negative.obj: shape '': face 1: vertex -999995 does not exist (the file "
            "has 3, numbered from 1)");
}

// 4. The vertex count sized the polygon's arrays before one vertex was read.
TEST(HostileInput, NffPolygonCountBeyondData) {
  EXPECT_EQ(loadError(regression("nff/polygon_count_4294967295.nff")),
            "polygon_count_4294967295.nff:2: 'p 4294967295' gives more vertices than the 19 "
            "bytes left in the file can hold");
}

// 5. tinygltf's default reader sized a vector by a folder's "length".
TEST(HostileInput, GltfBufferUriNamingAFolder) {
  EXPECT_EQ(loadError(regression("gltf/buffer_uri_directory.gltf")),
            "buffer_uri_directory.gltf: malformed glTF: File not found : .");
}

// 6. tinygltf indexes the buffer's first byte with vector::at when byteLength is 0.
TEST(HostileInput, GlbBufferByteLengthZero) {
  EXPECT_EQ(loadError(regression("gltf/buffer_bytelength_zero.glb")),
            "buffer_bytelength_zero.glb: malformed glTF: buffer 0: byteLength 0 is not an integer "
            ">= 1");
}

// An accessor with no bufferView is zeros: its count has no data behind it.
TEST(HostileInput, GltfAccessorCountWithoutData) {
  nlohmann::json g = test::triangleGltf();
  g["accessors"][0].erase("bufferView");
  g["accessors"][0]["count"] = 4294967295u;
  EXPECT_EQ(loadError(test::writeGltf("count.gltf", g)),
            "count.gltf: accessor 0: has no bufferView and 4294967295 elements of 12 bytes, more "
            "than the 1048576 bytes allowed for zeros");
}

// A node reached twice (a DAG, not a tree) multiplied instances exponentially.
TEST(HostileInput, GltfNodeWithTwoParents) {
  nlohmann::json g = test::triangleGltf();
  g["nodes"] = {{{"children", {1, 1}}}, {{"mesh", 0}}};
  EXPECT_EQ(loadError(test::writeGltf("dag.gltf", g)),
            "dag.gltf: node 0: node 1 is reached a second time (glTF nodes form a strict tree: "
            "one parent each)");
}

// PNG headers (signature and IHDR) whose size stb_image would allocate for before decoding.
std::vector<unsigned char> pngHeader(uint32_t width, uint32_t height) {
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A,
                                    0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (uint32_t v : {width, height}) {
    for (int shift = 24; shift >= 0; shift -= 8) png.push_back(uint8_t(v >> shift));
  }
  for (unsigned char c : {8, 6, 0, 0, 0, 0, 0, 0, 0}) png.push_back(c);  // RGBA8, CRC unchecked
  return png;
}

TEST(HostileInput, ImageHeadersRefusedBeforeDecoding) {
  const std::vector<unsigned char> wide = pngHeader(16385, 16);
  Status s = checkStbImageHeader(wide.data(), wide.size(), 16384, 16384, "wide.png");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "wide.png: the image is 16385 x 16 texels, over the limit of "
                               "16384 x 16384");
  // Within the side limit, the encoded size bounds the count: 33 bytes encode at most 540672.
  const std::vector<unsigned char> dense = pngHeader(16384, 16384);
  s = checkStbImageHeader(dense.data(), dense.size(), 16384, 16384, "dense.png");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "dense.png: the header claims 16384 x 16384 texels, more than "
                               "the file's 33 bytes can encode (at most 540672 texels)");
}

// 10,000 EXT_mesh_gpu_instancing instances of an 80,000-triangle strip, both made of zeros (no
// bufferView), so the file is a few hundred bytes: flattened, 800 million triangles. With the
// two-level BVH (docs/instancing.md) the mesh is stored once and the file loads; flattening it
// (--flatten-instances) is refused before anything is allocated.
TEST(HostileInput, InstancesThatWouldFlattenPastHostMemory) {
  nlohmann::json g = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"EXT_mesh_gpu_instancing"}},
      {"accessors", {{{"componentType", 5126}, {"count", 80002}, {"type", "VEC3"}},
                     {{"componentType", 5126}, {"count", 10000}, {"type", "VEC3"}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"mode", 5}}}}}}},
      {"nodes", {{{"mesh", 0},
                  {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", 1}}}}}}}}}},
      {"scenes", {{{"nodes", {0}}}}}};
  const std::filesystem::path path = test::writeGltf("instances.gltf", g);
  EXPECT_LT(std::filesystem::file_size(path), 1000u);
  // The limit is set so that the message is the same on every machine.
  setenv("CURTAIN_HOST_MEMORY_MB", "16384", 1);
  Result<Scene> loaded = loadScene(path);
  unsetenv("CURTAIN_HOST_MEMORY_MB");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->instances.size(), 10000u);
  // Stored once: 80,000 x 176 bytes + 10,000 x kBytesPerInstance (376) = 17.8 MB.
  const FlattenedSize stored = estimateFlattenedSize(loaded.value());
  EXPECT_EQ(stored.triangles, 80000u);
  EXPECT_EQ(stored.bytes, 80000u * 176u + 10000u * kBytesPerInstance);
  // 48 (Triangle) + 128 (BVH build) bytes per triangle: 800,000,000 x 176 = 140.8 GB.
  Status flat = checkFlattenedSize(loaded.value(), 16384ull << 20, /*instancing=*/false);
  ASSERT_FALSE(flat.ok());
  EXPECT_EQ(flat.error().message,
            "instances.gltf: flattening 10000 instances gives 800000000 triangles, "
            "about 140.8 GB in host memory, more than the 17.2 GB there is (host memory limit)");
}

// The image fuzz target's finding (tests/fuzz/regressions/image): a run-length encoded Radiance
// HDR whose second scanline ends inside a dump; stb_image 2.27 reads zeros past the end and never
// advances on a zero count, so it looped forever. Refused before stb sees it.
TEST(HostileInput, TruncatedHdrScanlineIsRefusedNotLoopedOn) {
  const std::string path = regression("image/hdr_rle_zero_count_at_end.hdr").string();
  Result<EnvironmentMap> map = loadEnvironmentMap(path);
  ASSERT_FALSE(map.ok());
  EXPECT_NE(map.error().message.find("Radiance HDR data ends inside scanline 1"), std::string::npos)
      << map.error().message;
}

}  // namespace
}  // namespace curtain
