// The height-map loaders (host/core/heightfield/heightfield_files.h): PGM P2 and P5 at 8 and 16
// bits, 16-bit PNG, and the exact message of each malformed input (design.md §4, "importers").
#include <gtest/gtest.h>

#include "core/heightfield/heightfield_files.h"
#include "hf_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

std::string errorOf(const Result<HeightSamples>& r) { return r.ok() ? "(no error)" : r.error().message; }

TEST(PgmLoader, AsciiWithComments) {
  Result<HeightSamples> r = parsePgm("P2\n# a comment\n3 2 # trailing\n10\n0 5 10\n10 5 0\n", "a.pgm");
  ASSERT_TRUE(r.ok()) << errorOf(r);
  EXPECT_EQ(r->width, 3u);
  EXPECT_EQ(r->height, 2u);
  const std::vector<float> want = {0.0f, 0.5f, 1.0f, 1.0f, 0.5f, 0.0f};
  EXPECT_EQ(r->heights, want);
}

TEST(PgmLoader, Binary8And16Bit) {
  std::string p8 = "P5 2 2 255\n";
  p8 += std::string("\x00\xff\x80\x01", 4);
  Result<HeightSamples> a = parsePgm(p8, "b8.pgm");
  ASSERT_TRUE(a.ok()) << errorOf(a);
  EXPECT_FLOAT_EQ(a->heights[1], 1.0f);
  EXPECT_FLOAT_EQ(a->heights[2], 128.0f / 255.0f);
  // 16-bit samples are big-endian (Netpbm).
  std::string p16 = "P5\n2 2\n65535\n";
  p16 += std::string("\x00\x00\xff\xff\x01\x00\x00\x02", 8);
  Result<HeightSamples> b = parsePgm(p16, "b16.pgm");
  ASSERT_TRUE(b.ok()) << errorOf(b);
  EXPECT_FLOAT_EQ(b->heights[0], 0.0f);
  EXPECT_FLOAT_EQ(b->heights[1], 1.0f);
  EXPECT_FLOAT_EQ(b->heights[2], 256.0f / 65535.0f);
  EXPECT_FLOAT_EQ(b->heights[3], 2.0f / 65535.0f);
}

TEST(PgmLoader, MalformedMessages) {
  EXPECT_EQ(errorOf(parsePgm("P6\n2 2\n255\n", "x.pgm")),
            "x.pgm: line 1: not a PGM file (magic number must be P2 or P5, got \"P6\")");
  EXPECT_EQ(errorOf(parsePgm("P2\n2 abc\n255\n", "x.pgm")),
            "x.pgm: line 2: expected the height (an integer 1..1073741824), got \"abc\"");
  EXPECT_EQ(errorOf(parsePgm("P2\n2", "x.pgm")),
            "x.pgm: line 2: unexpected end of file, expected the height");
  EXPECT_EQ(errorOf(parsePgm("P2\n1 5\n255\n", "x.pgm")),
            "x.pgm: line 2: a height field needs at least 2 x 2 samples, got 1 x 5");
  EXPECT_EQ(errorOf(parsePgm("P2 2 2\n\n70000\n", "x.pgm")),
            "x.pgm: line 3: expected the maxval (an integer 1..65535), got \"70000\"");
  EXPECT_EQ(errorOf(parsePgm("P2 2 2 9\n1 2\n3 10\n", "x.pgm")),
            "x.pgm: line 3: expected sample 3 (x 1, z 1) (an integer 0..9), got \"10\"");
  EXPECT_EQ(errorOf(parsePgm("P2 2 2 9\n1 2\n3\n", "x.pgm")),
            "x.pgm: line 4: unexpected end of file, expected sample 3 (x 1, z 1)");
  EXPECT_EQ(errorOf(parsePgm(std::string("P5 2 2 255\n\x01\x02\x03", 14), "x.pgm")),
            "x.pgm: byte 14: the raster ends after 3 of 4 samples (8-bit)");
  EXPECT_EQ(errorOf(parsePgm(std::string("P5 2 2 300\n\x00\x01\x00\x02\x00\x03\x01\x2d", 19), "x.pgm")),
            "x.pgm: byte 17: sample 3 is 301, above the maxval 300");
}

TEST(PngLoader, Grey16RoundTrip) {
  std::filesystem::path dir = outputDir("heightfield_png");
  std::vector<uint16_t> v = {0, 1, 65535, 40000, 12345, 2, 300, 65534};
  writeGrey16Png(dir / "h.png", 4, 2, v);
  Result<HeightSamples> r = loadHeightMap(dir / "h.png");
  ASSERT_TRUE(r.ok()) << errorOf(r);
  ASSERT_EQ(r->width, 4u);
  ASSERT_EQ(r->height, 2u);
  for (size_t i = 0; i < v.size(); ++i) EXPECT_FLOAT_EQ(r->heights[i], v[i] / 65535.0f) << i;
}

TEST(PngLoader, MalformedMessages) {
  std::filesystem::path dir = outputDir("heightfield_png_bad");
  writeFile(dir / "bad.png", "\x89PNG\r\n\x1a\nnot really");
  Result<HeightSamples> r = loadHeightMap(dir / "bad.png");
  ASSERT_FALSE(r.ok());
  // The chunk check before decoding (core/texture/image_limits.h) names the file and the chunk.
  EXPECT_EQ(r.error().message,
            (dir / "bad.png").string() + ": PNG chunk at byte 8 claims 1852797984 bytes, the file has 10 left");
  std::vector<uint16_t> one = {7, 8};
  writeGrey16Png(dir / "thin.png", 2, 1, one);
  EXPECT_EQ(errorOf(loadHeightMap(dir / "thin.png")),
            (dir / "thin.png").string() + ": a height field needs at least 2 x 2 samples, got 2 x 1");
  EXPECT_EQ(errorOf(loadHeightMap(dir / "missing.pgm")), (dir / "missing.pgm").string() + ": cannot open file");
  EXPECT_EQ(errorOf(loadHeightMap(dir / "h.tif")),
            (dir / "h.tif").string() + ": unknown height map format \".tif\" (expected .png (16-bit grey) or .pgm)");
}

}  // namespace
}  // namespace curtain::test
