// Bad input on the command line: each case exits with status 1 (an orderly error, not a signal or
// a crash) and prints one message that names the file or option, the place and the problem.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include "support/test_support.h"

namespace curtain::test {
namespace {


// Importers name the file by its file name (the folder is the user's own command line).
std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string writeFile(const std::string& name, const std::string& content) {
  std::filesystem::path path = outputDir("cli_bad_input") / name;
  std::ofstream(path) << content;
  return path.string();
}

void expectError(const std::string& args, const std::vector<std::string>& mentions) {
  RunResult r = runCurtain(args);
  EXPECT_EQ(r.exitCode, 1) << "curtain " << args << "\n" << r.output;
  EXPECT_NE(r.output.find("curtain: error: "), std::string::npos) << r.output;
  for (const std::string& m : mentions) {
    EXPECT_NE(r.output.find(m), std::string::npos) << "expected '" << m << "' in:\n" << r.output;
  }
}

TEST(CliBadInput, MissingFile) {
  expectError("render /no/such/scene.gltf -o /dev/null", {"/no/such/scene.gltf: no such file"});
  expectError("info /no/such/scene.json", {"/no/such/scene.json: no such file"});
}

TEST(CliBadInput, UnknownFormat) {
  std::string f = writeFile("scene.txt", "hello");
  expectError("render " + f, {f, "unknown scene format '.txt'"});
}

TEST(CliBadInput, MalformedJson) {
  std::string f = writeFile("broken.json", "{\n  \"spheres\": [ { \"center\": [0, 0, 0], }\n");
  expectError("render " + f + " -o /dev/null", {fileName(f)});
}

TEST(CliBadInput, JsonWrongTypeNamesThePath) {
  std::string f = writeFile("wrongtype.json", R"({"spheres": [{"center": [0, 0, 0], "radius": -1}]})");
  expectError("render " + f + " -o /dev/null", {fileName(f), "/spheres/0/radius"});
}

TEST(CliBadInput, MalformedGltf) {
  std::string f = writeFile("broken.gltf", "{ \"asset\": { \"version\": ");
  expectError("render " + f + " -o /dev/null", {fileName(f)});
}

TEST(CliBadInput, OutOfRangeIndices) {
  std::string f = writeFile("badindex.json", R"({
  "materials": {"m": {"kd": 0.5}},
  "meshes": [{"name": "tri", "material": "m", "positions": [[0,0,0],[1,0,0],[0,1,0]],
              "indices": [0, 1, 7]}]})");
  expectError("render " + f + " -o /dev/null", {fileName(f), "7", "out of range"});
}

// A glTF whose only vertex buffer (embedded as base64) holds a NaN coordinate.
TEST(CliBadInput, NanInVertexData) {
  // Three float3 positions: (0,0,0), (1,0,0), (NaN,1,0) = 36 bytes, little-endian.
  const unsigned char bytes[36] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                                   0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0, 0, 0,
                                   0, 0, 0xc0, 0x7f, 0, 0, 0x80, 0x3f, 0, 0, 0, 0};
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (int i = 0; i < 36; i += 3) {
    uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    for (int k = 3; k >= 0; --k) enc += b64[(v >> (6 * k)) & 63];
  }
  std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
    "nodes":[{"mesh":0}],"meshes":[{"name":"bad","primitives":[{"attributes":{"POSITION":0}}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
                  "min":[0,0,0],"max":[1,1,0]}],
    "bufferViews":[{"buffer":0,"byteLength":36}],
    "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" + enc + R"("}]})";
  std::string f = writeFile("nan.gltf", gltf);
  expectError("render " + f + " -o /dev/null", {fileName(f), "bad"});
  RunResult r = runCurtain("render " + f + " -o /dev/null");
  EXPECT_TRUE(r.output.find("NaN") != std::string::npos || r.output.find("finite") != std::string::npos)
      << r.output;
}

TEST(CliBadInput, ImageSize) {
  expectError("render --size 0x0 -o /dev/null", {"--size", "0x0", "at least 1"});
  expectError("render --size 100000x100000 -o /dev/null", {"--size", "100000x100000", "too large"});
  expectError("render --size 640 -o /dev/null", {"--size", "WIDTHxHEIGHT"});
  expectError("render --size axb -o /dev/null", {"--size", "'a'"});
}

TEST(CliBadInput, SampleCountAndDepth) {
  expectError("render --spp 0 -o /dev/null", {"--spp", "out of range"});
  expectError("render --spp -3 -o /dev/null", {"--spp", "'-3'"});
  expectError("render --max-depth 0 -o /dev/null", {"--max-depth", "out of range"});
  expectError("render --max-depth 1000 -o /dev/null", {"--max-depth", "out of range"});
}

// --wavelength: a visible wavelength, and only on a scene with spectral transport (the default
// scene runs RGB).
TEST(CliBadInput, Wavelength) {
  expectError("render --wavelength 200 -o /dev/null", {"--wavelength", "between 360", "830", "'200'"});
  expectError("render --wavelength green -o /dev/null", {"--wavelength", "'green'"});
  expectError("render --wavelength 550 --size 8x8 -o /dev/null",
              {"--wavelength", "needs spectral transport", "runs RGB"});
}

TEST(CliBadInput, UnknownOptionsAndCommands) {
  expectError("render --sppp 4", {"unknown option '--sppp'", "usage"});
  expectError("paint", {"unknown command 'paint'"});
  expectError("render --spp", {"--spp: missing value"});
}

TEST(CliBadInput, MissingDeviceListsWhatExists) {
  expectError("render --device no-such-gpu -o /dev/null", {"no suitable device", "no-such-gpu", "llvmpipe"});
}

TEST(CliBadInput, UnwritableOutput) {
  expectError("render --size 8x8 --spp 1 -o /no/such/dir/out.png", {"/no/such/dir/out.png"});
}

TEST(CliRender, DefaultSceneWritesPngExrAndStats) {
  std::filesystem::path dir = outputDir("cli_render");
  std::string png = (dir / "whitted.png").string(), exr = (dir / "whitted.exr").string(),
              stats = (dir / "stats.json").string();
  RunResult r = runCurtain("render -o " + png + " --exr " + exr + " --stats " + stats +
                           " --size 64x48 --spp 2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("rendered 2 spp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Mrays/s"), std::string::npos) << r.output;
  EXPECT_GT(std::filesystem::file_size(png), 100u);
  EXPECT_GT(std::filesystem::file_size(exr), 64u * 48u * 3u);
  std::ifstream s(stats);
  std::string json((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"samples_per_pixel\": 2", "\"camera\": 6144", "\"shadow\"", "\"mrays_per_second\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  }
}

TEST(CliInfo, DefaultSceneReport) {
  RunResult r = runCurtain("info");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* key :
       {"288 triangles", "2 spheres", "bvh:", "SAH cost", "references to", "4-wide nodes",
        "gpu buffers:", "features:", "left out:", "kernel variant: specialised", "refraction"}) {
    EXPECT_NE(r.output.find(key), std::string::npos) << key << " in:\n" << r.output;
  }
}

}  // namespace
}  // namespace curtain::test
