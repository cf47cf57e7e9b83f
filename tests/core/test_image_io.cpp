#include <gtest/gtest.h>

#include "core/image_io.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

TEST(ImageIo, SrgbTransferFunction) {
  EXPECT_EQ(linearToSrgb8(0.0f), 0);
  EXPECT_EQ(linearToSrgb8(1.0f), 255);
  EXPECT_EQ(linearToSrgb8(2.0f), 255);
  EXPECT_EQ(linearToSrgb8(-1.0f), 0);
  EXPECT_EQ(linearToSrgb8(std::nanf("")), 0);
  EXPECT_EQ(linearToSrgb8(0.5f), 188);         // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
  EXPECT_NEAR(linearToSrgb(0.002f), 0.02584f, 1e-6f);  // linear segment
}

TEST(ImageIo, ExrRoundTripIsLinearAndExact) {
  LinearImage img{3, 2, {{0, 0, 0}, {1, 2, 3}, {0.5f, 1e-4f, 100.0f}, {7, 8, 9}, {0.1f, 0.2f, 0.3f}, {4, 5, 6}}};
  std::filesystem::path p = outputDir("image_io") / "round.exr";
  ASSERT_TRUE(writeExr(p, img).ok());
  auto back = readExr(p);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->width, 3u);
  ASSERT_EQ(back->height, 2u);
  for (size_t i = 0; i < img.pixels.size(); ++i) EXPECT_EQ(back->pixels[i], img.pixels[i]);
}

TEST(ImageIo, PngRoundTripThroughSrgb) {
  LinearImage img{2, 1, {{0.5f, 0.0f, 1.0f}, {0.2f, 0.7f, 0.0f}}};
  std::filesystem::path p = outputDir("image_io") / "round.png";
  ASSERT_TRUE(writeImage(p, img).ok());
  auto back = readPng(p);
  ASSERT_TRUE(back.ok());
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back->pixels[i][c], img.pixels[i][c], 0.005f);
  }
}

TEST(ImageIo, ErrorsNameTheFile) {
  LinearImage img{1, 1, {{0, 0, 0}}};
  Status s = writeImage("/no/such/folder/x.png", img);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("/no/such/folder/x.png"), std::string::npos);
  Status e = writeImage("x.bmp", img);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("unknown image extension '.bmp'"), std::string::npos);
  EXPECT_FALSE(readExr("/no/such.exr").ok());
  // A failed EXR write: an error naming the file, and (under tools/sanitize.sh) no leak.
  Status x = writeExr("/no/such/folder/x.exr", img);
  ASSERT_FALSE(x.ok());
  EXPECT_NE(x.error().message.find("/no/such/folder/x.exr: cannot write EXR"), std::string::npos)
      << x.error().message;
}

}  // namespace
}  // namespace curtain::test
