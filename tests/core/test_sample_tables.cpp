// The foundation's pixel table: a (0,2)-sequence, so every prefix of length 2^k has exactly one
// point in each elementary interval of area 2^-k (all 2^a x 2^b shapes with a + b = k).
#include <gtest/gtest.h>

#include <vector>

#include "core/sample_tables.h"

namespace curtain::test {
namespace {

TEST(PixelTable, EveryPowerOfTwoPrefixIsStratifiedInEveryElementaryInterval) {
  std::vector<glm::vec2> t = makeStratified02Table(4096, 17);
  for (uint32_t k = 0; k <= 12; ++k) {
    uint32_t n = 1u << k;
    for (uint32_t a = 0; a <= k; ++a) {
      uint32_t nx = 1u << a, ny = 1u << (k - a);
      std::vector<int> count(n, 0);
      for (uint32_t i = 0; i < n; ++i) {
        uint32_t cx = std::min(uint32_t(t[i].x * nx), nx - 1), cy = std::min(uint32_t(t[i].y * ny), ny - 1);
        ++count[cy * nx + cx];
      }
      for (int c : count) ASSERT_EQ(c, 1) << "prefix " << n << " intervals " << nx << "x" << ny;
    }
  }
}

TEST(PixelTable, SeedsScrambleDifferentlyAndDeterministically) {
  EXPECT_EQ(makeStratified02Table(64, 1), makeStratified02Table(64, 1));
  EXPECT_NE(makeStratified02Table(64, 1), makeStratified02Table(64, 2));
}

TEST(PixelTable, PixelShiftStaysInTheUnitSquareAndDecorrelatesPixels) {
  std::vector<glm::vec2> t = makeStratified02Table(16, 3);
  glm::vec2 a = pixelSamplePosition(t, 0, 0, 0, 1), b = pixelSamplePosition(t, 1, 0, 0, 1);
  EXPECT_NE(a, b);
  for (uint32_t y = 0; y < 32; ++y) {
    for (uint32_t x = 0; x < 32; ++x) {
      for (uint32_t s = 0; s < 40; ++s) {
        glm::vec2 p = pixelSamplePosition(t, x, y, s, 9);
        ASSERT_TRUE(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f);
      }
    }
  }
}

}  // namespace
}  // namespace curtain::test
