// The one per-pixel image comparison of the test suite (issue 17): two linear images of the same
// size, a pixel "diverged" where some channel differs by more than a threshold (a ray tree that
// took another branch), and bounds on how many diverged, how far off they are in total and the
// mean error over every pixel. Allowances are counts of pixels set from measured figures, never a
// fraction of the image: a bug confined to a small object or one light type must exceed them.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace curtain::test {

struct ImageDiff {
  size_t pixels = 0;           // pixels compared
  size_t diverged = 0;         // pixels where some channel differs by more than the threshold
  double divergedError = 0.0;  // sum over diverged pixels of their mean |a - b| over RGB
  double meanAbs = 0.0;        // mean |a - b| over every pixel and channel (diverged included)
  double maxAbs = 0.0;         // largest |a - b| of any channel; +inf where either is not finite
  size_t brighter = 0, darker = 0;  // diverged pixels where a's RGB sum is above / not above b's
  double fractionDiverged() const { return pixels ? double(diverged) / double(pixels) : 0.0; }
};

// A size mismatch is a test failure (ADD_FAILURE) and compares the common prefix.
ImageDiff compareImages(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b,
                        double threshold = 1e-3);

// What a comparison may show. Each caller writes beside each field the figure it measured and
// the margin ("measured 0, bound 2").
struct ImageBounds {
  size_t diverged = 0;         // at most this many diverged pixels
  double divergedError = 0.0;  // at most this summed error over them (ImageDiff::divergedError)
  double meanAbs = 0.0;        // mean |a - b| over all pixels at most this
};

// Passes when every figure is within its bound; the message names each figure and bound.
::testing::AssertionResult withinBounds(const ImageDiff& d, const ImageBounds& b);

// One line: "N/M diverged (err S, B brighter D darker), mean |diff| X, max Y".
std::string describe(const ImageDiff& d);

}  // namespace curtain::test
