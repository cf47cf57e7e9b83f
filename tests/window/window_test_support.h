// Window tests run `curtain view` in a real window on a private Xvfb server (CI has no display):
// one server per test process, on a display number Xvfb picks itself (-displayfd), so parallel
// CTest runs never collide; it dies with the test process (PR_SET_PDEATHSIG) even after a crash.
#pragma once

#include "support/test_support.h"
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace curtain::test {


// ":N" of this process's Xvfb, started on first use; "" (and a test failure) if it cannot start.
std::string xvfbDisplay();

// Runs `curtain ARGS` in `dir`. With a display: DISPLAY set to the Xvfb one; without: DISPLAY and
// WAYLAND_DISPLAY removed. XDG_RUNTIME_DIR is set to a private folder when unset.
RunResult runCurtainIn(const std::filesystem::path& dir, const std::string& args, bool withDisplay = true);

struct Rgba8 {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;  // RGBA, row-major, top row first
};
Rgba8 readPng8(const std::filesystem::path& path);  // width 0 if unreadable

struct ImageDiff {
  int maxDiff = 0;            // largest |a - b| over all pixels and RGB channels, in 8-bit levels
  double fractionDiffering = 0.0;  // pixels with any channel differing
  double fractionOver2 = 0.0;      // pixels with some channel differing by more than 2 levels
  double meanAbsDiff = 0.0;        // over RGB channels
};
ImageDiff compareImages(const Rgba8& a, const Rgba8& b);  // same size required

void writeText(const std::filesystem::path& path, const std::string& text);

}  // namespace curtain::test
