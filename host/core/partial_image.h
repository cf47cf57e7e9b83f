// Partial renders and their merge (docs/scale_out.md, "The accumulation contract").
//
// A partial holds the raw per-pixel float sums of samples [first, end) of one render's sample
// sequence, accumulated from zero in sample-index order exactly as shaders/trace.comp adds them:
// `all` (rgb radiance sum by Kahan's compensated summation, w = sample count), its compensation,
// and `odd` (the odd half-buffer of the error estimate, render/renderer.h ErrorEstimate, a plain
// float sum). A merge folds the partials in increasing range order, starting from the partial
// that holds sample 0: it continues the first partial's Kahan summation of the rgb sums with each
// next partial's rgb sum (and, where it is not zero, minus that partial's compensation), and adds
// counts and odd sums in float. Hence:
//  - bit-identical to the single run when every range after the first holds one sample (a
//    one-sample partial's sum is the sample and its compensation 0, so each step is the GPU's
//    own step for that sample);
//  - otherwise a merged rgb sum, like the single run's, is within about 2 u of the exact sum of
//    the samples (u = 2^-24; Kahan's bound 2u + O(n u^2) relative for the non-negative terms, Higham,
//    "Accuracy and Stability of Numerical Algorithms", 2nd ed., §4.3), for any number of samples
//    and partials: the two differ by a few u (measured figures in tests/cli/test_scale_out.cpp);
//  - counts are integers below 2^24, so they add exactly.
//
// File: a scanline OpenEXR (ZIP, lossless) of 11 FLOAT channels, "comp.B", "comp.G", "comp.R",
// "odd.B", "odd.G", "odd.R", "odd.count", "sum.B", "sum.G", "sum.R", "sum.count" (alphabetical,
// as OpenEXR lists them), and string attributes (kPartialAttribute*) for what must match before
// sums may be added. Format 1 (before the compensation) had no "comp" channels; it is refused.
#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "error.h"

namespace curtain {

struct AccumulationSums {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec4> all;  // row-major, y = 0 at the top: rgb sum, w = sample count
  std::vector<glm::vec4> odd;  // the odd half-buffer, same layout
  // Kahan's running compensation of all's rgb, as trace.comp leaves it (the exact sum is about
  // all.rgb - compensation; all.rgb alone is within 2 u of it). Same layout.
  std::vector<glm::vec3> compensation;
};

// What a partial's header says (all strings in the file; numbers in decimal).
struct PartialInfo {
  std::string sceneHash;  // "curtain.sceneHash": sceneContentHash as 16 hex digits
  std::string options;    // "curtain.options": "key=value" pairs, one space between, fixed order
  uint32_t first = 0;     // "curtain.sampleFirst": first sample index
  uint32_t end = 0;       // "curtain.sampleEnd": one past the last
  uint32_t total = 0;     // "curtain.sampleTotal": samples in the whole run's sequence (--spp)
  std::string version;    // "curtain.version": e.g. "0.1.0"
  std::string commit;     // "curtain.commit": git commit the binary was configured at, or ""
  std::string scene;      // "curtain.scene": the scene's source, for messages only
  std::string device;     // "curtain.device": the Vulkan device, for messages only
};

inline constexpr const char* kPartialFormatAttribute = "curtain.partial";  // value "1"
inline constexpr const char* kPartialFormatVersion = "2";

struct PartialImage {
  PartialInfo info;
  AccumulationSums sums;
};

Status writePartialExr(const std::filesystem::path& path, const PartialImage& partial);
// Refuses (naming the file) anything but a Curtain partial of format 2 with all 11 float channels.
Result<PartialImage> readPartialExr(const std::filesystem::path& path);

// A partial's header alone (its sums are not read), with the file and the image size.
struct PartialHeader {
  std::string file;
  PartialInfo info;
  uint32_t width = 0;
  uint32_t height = 0;
};
Result<PartialHeader> readPartialHeader(const std::filesystem::path& path);

struct MergeResult {
  AccumulationSums sums;
  PartialInfo info;                  // the first partial's, with end the last one's
  std::vector<PartialHeader> parts;  // in range order
  uint32_t samples = 0;              // samples per pixel merged
  std::vector<std::string> notes;    // differences that do not refuse (version, device)
};

// Reads every header and checks them before any sums are read; refusals name the files:
// different scene hashes, different options, different sizes, overlapping ranges, and (unless
// allowGaps) samples of [0, total) that no partial holds. Then adds the partials' sums by the
// contract above, reading one partial at a time (memory: the result and one partial).
Result<MergeResult> mergePartialFiles(const std::vector<std::string>& files, bool allowGaps);

// The mean radiance of each pixel: sum / count (0 where the count is 0), as the renderer's
// linear image.
std::vector<glm::vec3> meanRadiance(const AccumulationSums& sums);

}  // namespace curtain
