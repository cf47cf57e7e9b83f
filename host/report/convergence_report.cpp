#include "report/convergence_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace curtain {

namespace fs = std::filesystem;

namespace {

std::string samplerName(sampling::SamplerKind k) { return std::string(sampling::samplerKindName(k)); }

// Text for an SVG element (scene names such as "<built-in: whitted>").
std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Prints one mean LDR-FLIP per line for the images listed in argv[2], against argv[1].
const char* kFlipScript = R"(# Written by `curtain converge`: mean LDR-FLIP of each image listed in argv[2] against argv[1].
import sys
import flip_evaluator as flip
reference = sys.argv[1]
for line in open(sys.argv[2]):
    test = line.strip()
    if test:
        _, mean, _ = flip.evaluate(reference, test, "LDR")
        print(mean, flush=True)
)";

// The numbers `command` prints, one per line (popen); empty when it cannot start.
std::vector<double> readNumbersFrom(const std::string& command) {
  std::vector<double> values;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    double v;
    while (std::fscanf(pipe, "%lf", &v) == 1) values.push_back(v);
    pclose(pipe);
  }
  return values;
}

}  // namespace

std::string convergenceCsv(const std::vector<ConvergencePoint>& points) {
  std::ostringstream o;
  o << "sampler,spp,wall_seconds,gpu_seconds,setup_seconds,rmse,relmse,mae,"
       "estimated_rmse,estimated_relmse,flip\n";
  char buf[512];
  for (const ConvergencePoint& p : points) {
    std::snprintf(buf, sizeof(buf), "%s,%u,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,",
                  samplerName(p.sampler).c_str(), p.spp, p.wallSeconds, p.gpuSeconds, p.setupSeconds,
                  p.error.rmse, p.error.relMse, p.error.meanAbs, p.estimate.rmse, p.estimate.relMse);
    o << buf;
    if (p.flip) o << fmt("%.6g", *p.flip);
    o << "\n";
  }
  return o.str();
}

namespace {

// Colour-blind-safe colours (Okabe & Ito 2008), one per sampler, and a marker shape each so that
// the lines can be told apart in grey too.
const char* samplerColour(sampling::SamplerKind k) {
  switch (k) {
    case sampling::SamplerKind::Random: return "#D55E00";
    case sampling::SamplerKind::Stratified: return "#0072B2";
    case sampling::SamplerKind::BlueNoise: return "#009E73";
  }
  return "#000000";
}

std::string marker(sampling::SamplerKind k, double x, double y, const char* colour) {
  char buf[256];
  switch (k) {
    case sampling::SamplerKind::Random:
      std::snprintf(buf, sizeof(buf), "<circle cx='%.1f' cy='%.1f' r='3.5' fill='%s'/>", x, y, colour);
      break;
    case sampling::SamplerKind::Stratified:
      std::snprintf(buf, sizeof(buf), "<rect x='%.1f' y='%.1f' width='7' height='7' fill='%s'/>",
                    x - 3.5, y - 3.5, colour);
      break;
    default:
      std::snprintf(buf, sizeof(buf), "<path d='M%.1f %.1f l4 7 h-8 z' fill='%s'/>", x, y - 4.5, colour);
  }
  return buf;
}

std::string decadeLabel(int e) {
  if (e >= -2 && e <= 3) return fmt("%g", std::pow(10.0, e));
  return "1e" + std::to_string(e);
}

struct Axis {
  int lo = 0, hi = 1;  // decades
  double pixelLo = 0, pixelHi = 1;
  double map(double v) const {
    const double f = (std::log10(v) - lo) / double(hi - lo);
    return pixelLo + f * (pixelHi - pixelLo);
  }
};

Axis decadesCovering(const std::vector<double>& values) {
  double lo = 1e300, hi = -1e300;
  for (double v : values) {
    if (v > 0.0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  Axis a;
  if (lo > hi) return a;
  a.lo = int(std::floor(std::log10(lo)));
  a.hi = int(std::ceil(std::log10(hi)));
  if (a.hi <= a.lo) a.hi = a.lo + 1;
  return a;
}

}  // namespace

std::string convergenceSvg(const std::vector<ConvergencePoint>& points, const std::string& title,
                           double target) {
  const double W = 1000, H = 470;
  std::ostringstream o;
  o << "<?xml version='1.0' encoding='UTF-8'?>\n"
    << "<svg xmlns='http://www.w3.org/2000/svg' version='1.1' width='" << W << "' height='" << H
    << "' viewBox='0 0 " << W << " " << H << "' font-family='DejaVu Sans, Arial, sans-serif'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n"
    << "<text x='" << W / 2 << "' y='24' font-size='16' text-anchor='middle'>" << xmlEscape(title) << "</text>\n";
  std::vector<double> errs, times, spps;
  for (const ConvergencePoint& p : points) {
    errs.push_back(p.error.relMse);
    times.push_back(p.wallSeconds);
    spps.push_back(p.spp);
  }
  errs.push_back(target);
  const std::vector<SamplerSummary> summary = summarizeConvergence(points, target);
  Axis yAxis = decadesCovering(errs);
  for (int panel = 0; panel < 2; ++panel) {
    const bool vsTime = panel == 0;
    const double left = 80 + panel * 480, top = 50, width = 400, height = 330;
    Axis x = decadesCovering(vsTime ? times : spps);
    x.pixelLo = left, x.pixelHi = left + width;
    Axis y = yAxis;
    y.pixelLo = top + height, y.pixelHi = top;
    o << "<g font-size='12'>\n";
    // Grid: a line per decade, fainter lines at 2..9 times it.
    for (const Axis* a : {&x, &y}) {
      const bool isX = a == &x;
      for (int e = a->lo; e <= a->hi; ++e) {
        for (int m = 1; m <= (e < a->hi ? 9 : 1); ++m) {
          const double p = a->map(m * std::pow(10.0, e));
          const char* stroke = m == 1 ? "#bbbbbb" : "#eeeeee";
          if (isX) {
            o << "<line x1='" << p << "' y1='" << top << "' x2='" << p << "' y2='" << top + height
              << "' stroke='" << stroke << "'/>\n";
          } else {
            o << "<line x1='" << left << "' y1='" << p << "' x2='" << left + width << "' y2='" << p
              << "' stroke='" << stroke << "'/>\n";
          }
          if (m != 1) continue;
          if (isX) {
            o << "<text x='" << p << "' y='" << top + height + 16 << "' text-anchor='middle'>"
              << decadeLabel(e) << "</text>\n";
          } else {
            o << "<text x='" << left - 6 << "' y='" << p + 4 << "' text-anchor='end'>"
              << decadeLabel(e) << "</text>\n";
          }
        }
      }
    }
    o << "<rect x='" << left << "' y='" << top << "' width='" << width << "' height='" << height
      << "' fill='none' stroke='black'/>\n";
    o << "<text x='" << left + width / 2 << "' y='" << top + height + 36 << "' text-anchor='middle'>"
      << (vsTime ? "wall time of the dispatches (s)" : "samples per pixel") << "</text>\n";
    o << "<text transform='translate(" << left - 52 << " " << top + height / 2
      << ") rotate(-90)' text-anchor='middle'>relMSE against the reference</text>\n";
    // The target, dashed.
    const double ty = y.map(target);
    o << "<line x1='" << left << "' y1='" << ty << "' x2='" << left + width << "' y2='" << ty
      << "' stroke='black' stroke-dasharray='6 4'/>\n"
      << "<text x='" << left + width - 4 << "' y='" << ty - 5 << "' text-anchor='end'>relMSE "
      << fmt("%g", target) << "</text>\n";
    // In the spp panel a grey guide of slope -1, Monte Carlo's rate for independent samples,
    // through the first point of the first sampler: a line steeper than it beats random sampling.
    if (!vsTime && !points.empty() && points.front().error.relMse > 0.0) {
      const ConvergencePoint p0 = pointsOf(points, points.front().sampler).front();
      const double x1 = std::pow(10.0, x.hi);
      const double y1 = p0.error.relMse * double(p0.spp) / x1;
      o << "<line x1='" << x.map(p0.spp) << "' y1='" << y.map(p0.error.relMse) << "' x2='"
        << x.map(x1) << "' y2='" << std::min(top + height, y.map(y1))
        << "' stroke='#888888' stroke-dasharray='2 3'/>\n";
      // The label sits 45% along the guide, away from the lines' common start.
      const double lx = std::pow(10.0, x.lo + 0.45 * (x.hi - x.lo));
      const double lyv = p0.error.relMse * double(p0.spp) / lx;
      o << "<text x='" << x.map(lx) + 4 << "' y='" << y.map(lyv) - 6
        << "' fill='#666666'>slope -1 (1/N)</text>\n";
    }
    o << "<svg x='" << left << "' y='" << top << "' width='" << width << "' height='" << height
      << "' overflow='hidden'><g transform='translate(" << -left << " " << -top << ")'>\n";
    for (const SamplerSummary& s : summary) {
      const char* colour = samplerColour(s.sampler);
      std::vector<ConvergencePoint> pts = pointsOf(points, s.sampler);
      o << "<polyline fill='none' stroke='" << colour << "' stroke-width='2' points='";
      for (const ConvergencePoint& p : pts) {
        const double px = vsTime ? p.wallSeconds : p.spp;
        if (px > 0.0 && p.error.relMse > 0.0) o << x.map(px) << "," << y.map(p.error.relMse) << " ";
      }
      o << "'/>\n";
      for (const ConvergencePoint& p : pts) {
        const double px = vsTime ? p.wallSeconds : p.spp;
        if (px > 0.0 && p.error.relMse > 0.0) o << marker(s.sampler, x.map(px), y.map(p.error.relMse), colour) << "\n";
      }
    }
    o << "</g></svg>\n";
    // Legend, in the panel's lower left corner, with each line's fitted slope.
    double ly = top + height - 14 - 18.0 * double(summary.size() - 1);
    o << "<rect x='" << left + 8 << "' y='" << ly - 14 << "' width='190' height='"
      << 18.0 * double(summary.size()) + 8 << "' fill='white' fill-opacity='0.85' stroke='#999999'/>\n";
    for (const SamplerSummary& s : summary) {
      const char* colour = samplerColour(s.sampler);
      o << "<line x1='" << left + 14 << "' y1='" << ly - 4 << "' x2='" << left + 40 << "' y2='"
        << ly - 4 << "' stroke='" << colour << "' stroke-width='2'/>"
        << marker(s.sampler, left + 27, ly - 4, colour) << "<text x='" << left + 46 << "' y='" << ly
        << "'>" << samplerName(s.sampler) << ", slope "
        << fmt("%.2f", vsTime ? s.vsTime.slope : s.vsSpp.slope) << "</text>\n";
      ly += 18;
    }
    o << "</g>\n";
  }
  o << "<text x='" << W / 2 << "' y='" << H - 12 << "' font-size='12' text-anchor='middle' fill='#444444'>"
    << "lower is better; at equal time the lowest line wins</text>\n";
  o << "</svg>\n";
  return o.str();
}

std::string convergenceMarkdown(const ConvergenceReport& r, const std::vector<ConvergencePoint>& points) {
  std::ostringstream o;
  const std::vector<SamplerSummary> summary = summarizeConvergence(points, r.target);
  o << "# Convergence: `" << r.scene << "`\n\n"
    << "- image " << r.width << "x" << r.height << ", device " << r.device << "\n"
    << "- reference: " << r.reference;
  if (r.referenceRelMse > 0.0) o << " (its own estimated relMSE " << fmt("%.3g", r.referenceRelMse) << ", the floor under every row)";
  o << "\n- relMSE = mean over pixels and channels of (x - r)^2 / (r^2 + 0.01); times are the "
       "dispatches' wall time (renderer set-up excluded, listed in the CSV)\n"
    << "- FLIP: " << r.flipNote << "\n\n"
    << "![relMSE against time and spp](convergence.svg)\n\n"
    << "| sampler | slope vs spp | slope vs time | relMSE at " << (summary.empty() ? 0 : summary[0].last.spp)
    << " spp | time to relMSE " << fmt("%g", r.target) << " | GPU time | spp at it |\n"
    << "|---|---|---|---|---|---|---|\n";
  const SamplerSummary* best = nullptr;
  for (const SamplerSummary& s : summary) {
    o << "| " << samplerName(s.sampler) << " | " << fmt("%.2f", s.vsSpp.slope) << " | "
      << fmt("%.2f", s.vsTime.slope) << " | " << fmt("%.3g", s.last.error.relMse) << " | ";
    if (s.toTarget) {
      o << fmt("%.3g s", s.toTarget->seconds) << (s.toTarget->reached ? "" : " (extrapolated)") << " | "
        << (s.toTargetGpu ? fmt("%.3g s", s.toTargetGpu->seconds) : std::string("-")) << " | "
        << fmt("%.0f", s.toTarget->spp) << " |\n";
      if (!best || s.toTarget->seconds < best->toTarget->seconds) best = &s;
    } else {
      o << "not reached, no decrease to extrapolate | - | - |\n";
    }
  }
  if (best) {
    o << "\nFastest to relMSE " << fmt("%g", r.target) << ": **" << samplerName(best->sampler) << "** ("
      << fmt("%.3g s", best->toTarget->seconds) << (best->toTarget->reached ? "" : ", extrapolated") << ").\n";
  }
  o << "\nSlopes are least-squares fits of log10(relMSE) over all rows; -1 is the rate of independent "
       "samples (variance ~ 1/N), steeper is better.\n\n"
    << "| sampler | spp | wall s | GPU s | RMSE | relMSE | MAE | estimated relMSE | FLIP |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  for (const ConvergencePoint& p : points) {
    o << "| " << samplerName(p.sampler) << " | " << p.spp << " | " << fmt("%.3g", p.wallSeconds) << " | "
      << fmt("%.3g", p.gpuSeconds) << " | " << fmt("%.4g", p.error.rmse) << " | " << fmt("%.4g", p.error.relMse)
      << " | " << fmt("%.4g", p.error.meanAbs) << " | "
      << (p.spp > 1 ? fmt("%.4g", p.estimate.relMse) : std::string("-")) << " | "
      << (p.flip ? fmt("%.4f", *p.flip) : std::string("-")) << " |\n";
  }
  return o.str();
}

Status writeText(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f) return makeError(path.string(), "cannot open for writing");
  f << text;
  if (!f) return makeError(path.string(), "write failed");
  return {};
}

Status writeConvergenceReports(const fs::path& dir, const std::vector<ConvergencePoint>& points,
                               const ConvergenceReport& report, const std::string& title) {
  CURTAIN_TRY(writeText(dir / "convergence.csv", convergenceCsv(points)));
  CURTAIN_TRY(writeText(dir / "convergence.svg", convergenceSvg(points, title, report.target)));
  CURTAIN_TRY(writeText(dir / "summary.md", convergenceMarkdown(report, points)));
  return {};
}

std::string findFlipPython() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("CURTAIN_PYTHON")) candidates.push_back(env);
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back((self.parent_path() / "crosscheck-venv/bin/python").string());
  candidates.push_back("python3");
  for (const std::string& py : candidates) {
    if (py.find('/') != std::string::npos && !fs::exists(py)) continue;
    const std::string cmd = shellQuote(py) + " -c 'import flip_evaluator' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return {};
}

FlipScores evaluateFlip(const std::string& python, const fs::path& workDir, const fs::path& reference,
                        const std::vector<fs::path>& images) {
  FlipScores scores;
  std::string list;
  for (const fs::path& p : images) list += p.string() + "\n";
  const fs::path script = workDir / "flip_eval.py", listFile = workDir / "images.txt";
  Status st = writeText(script, kFlipScript);
  if (st.ok()) st = writeText(listFile, list);
  const std::string cmd = shellQuote(python) + " " + shellQuote(script.string()) + " " +
                          shellQuote(reference.string()) + " " + shellQuote(listFile.string());
  const std::vector<double> flips = st.ok() ? readNumbersFrom(cmd) : std::vector<double>{};
  if (flips.size() == images.size()) {
    scores.means = flips;
    scores.note = "mean LDR-FLIP of each sRGB PNG against the reference's (flip-evaluator, " + python + ")";
  } else {
    scores.note = "failed: " + (st.ok() ? cmd : st.error().message) + " gave " +
                  std::to_string(flips.size()) + " of " + std::to_string(images.size()) + " values";
  }
  return scores;
}

Status convertSvgToPng(const fs::path& svg, const fs::path& png) {
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0) return {};
  const std::string cmd = "rsvg-convert -o " + shellQuote(png.string()) + " " + shellQuote(svg.string());
  if (std::system(cmd.c_str()) != 0) return Error{cmd + " failed"};
  return {};
}

}  // namespace curtain
