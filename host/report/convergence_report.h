// The files `curtain converge` writes from its measurements (render/convergence.h): the CSV, the
// log-log plot (SVG, no dependencies; a PNG of it where rsvg-convert is installed), the Markdown
// summary, and LDR-FLIP scores through an external Python with flip-evaluator. Nothing here
// renders; everything here writes or runs another program.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/convergence.h"

namespace curtain {

// One row per measurement: sampler, spp, times, errors, estimate, FLIP (empty when absent).
std::string convergenceCsv(const std::vector<ConvergencePoint>& points);

// Two log-log panels, relMSE against wall time and against spp, one line per sampler, a dashed
// line at `target`, a legend; self-contained SVG 1.1.
std::string convergenceSvg(const std::vector<ConvergencePoint>& points, const std::string& title,
                           double target);

struct ConvergenceReport {
  std::string scene;
  std::string device;
  uint32_t width = 0, height = 0;
  std::string reference;  // what the reference is (file, GPU render or oracle, its spp and seed)
  double referenceRelMse = 0.0;  // its own estimated relMSE (0: unknown)
  std::string flipNote;   // why FLIP is absent, or how it was computed
  double target = 0.01;
};
std::string convergenceMarkdown(const ConvergenceReport& report,
                                const std::vector<ConvergencePoint>& points);


// Writes `text` to `path` as it is (binary). Errors name the path.
Status writeText(const std::filesystem::path& path, const std::string& text);

// convergence.csv, convergence.svg (titled `title`) and summary.md in `dir`.
Status writeConvergenceReports(const std::filesystem::path& dir,
                               const std::vector<ConvergencePoint>& points,
                               const ConvergenceReport& report, const std::string& title);

// The Python that imports flip_evaluator: $CURTAIN_PYTHON, else the venv that
// tools/crosscheck/setup_venv.sh makes beside the running binary (crosscheck-venv/), else python3
// on the PATH. Empty when none does.
std::string findFlipPython();

// Mean LDR-FLIP (Andersson et al. 2020) of each PNG in `images` against `reference`, through
// `python` (popen of a script written to workDir/flip_eval.py, the list to workDir/images.txt).
// `means` holds one value per image, in order, when every one was evaluated; `note` says how they
// were computed, or why they were not.
struct FlipScores {
  std::optional<std::vector<double>> means;
  std::string note;
};
FlipScores evaluateFlip(const std::string& python, const std::filesystem::path& workDir,
                        const std::filesystem::path& reference,
                        const std::vector<std::filesystem::path>& images);

// A PNG of the SVG at `svg` by librsvg's rsvg-convert (system()), for viewers without SVG.
// Nothing when rsvg-convert is not installed; an Error naming the command when it fails.
Status convertSvgToPng(const std::filesystem::path& svg, const std::filesystem::path& png);

}  // namespace curtain
