// Window tests run `curtain view` in a real window on a private Xvfb server (CI has no display):
// one server per test process, on a display number Xvfb picks itself (-displayfd), so parallel
// CTest runs never collide; it dies with the test process (PR_SET_PDEATHSIG) even after a crash.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "support/image_compare.h"
#include "support/test_support.h"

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

// The shared comparison (support/image_compare.h) of two 8-bit images, in levels (0..255): a
// pixel diverges where some RGB channel differs by more than `thresholdLevels`. A size mismatch
// is a test failure and returns an ImageDiff of 0 pixels (which no bound accepts).
ImageDiff compareImages(const Rgba8& a, const Rgba8& b, double thresholdLevels);

void writeText(const std::filesystem::path& path, const std::string& text);

}  // namespace curtain::test
