// bench_scaling: for each SPD generator at the sizes present in ../shared/scenes/spd,
// BVH build time, node count, SAH cost, and GPU trace time per ray against primitive count, as a
// markdown table and a log-log SVG plot. With a BVH the cost per ray should grow about like
// log(primitives); the fitted exponent of time against primitives (close to 0 for logarithmic
// growth, 1 for linear) is printed per family.
//   bench_scaling [--size WxH] [--repeat R] [--out DIR] [--shared DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "core/parse_number.h"
#include "core/scene_loader.h"
#include "render/renderer.h"
#include "vk/context.h"
#include "tool_options.h"

using namespace curtain;
using curtain::tools::optionValue;
using curtain::tools::valueOrExit;

namespace {

struct Row {
  std::string family, file;
  size_t prims = 0, nodes = 0;
  double buildSeconds = 0, sah = 0, nsPerRay = 0, msPerSample = 0;
};

// Least-squares slope of log(y) against log(x).
double logLogSlope(const std::vector<Row>& rows) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const Row& r : rows) {
    if (r.prims == 0 || r.nsPerRay <= 0) continue;
    double x = std::log(double(r.prims)), y = std::log(r.nsPerRay);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  double d = n * sxx - sx * sx;
  return n >= 2 && d > 0 ? (n * sxy - sx * sy) / d : 0.0;
}

void writeSvg(const std::filesystem::path& path, const std::map<std::string, std::vector<Row>>& families) {
  const double W = 720, H = 480, L = 70, R = 150, T = 30, B = 50;
  double minX = 1e30, maxX = 0, minY = 1e30, maxY = 0;
  for (const auto& [f, rows] : families) {
    for (const Row& r : rows) {
      minX = std::min(minX, double(r.prims)), maxX = std::max(maxX, double(r.prims));
      minY = std::min(minY, r.nsPerRay), maxY = std::max(maxY, r.nsPerRay);
    }
  }
  double lx0 = std::floor(std::log10(minX)), lx1 = std::ceil(std::log10(maxX));
  double ly0 = std::floor(std::log10(minY)), ly1 = std::ceil(std::log10(maxY));
  if (ly1 <= ly0) ly1 = ly0 + 1;
  auto px = [&](double x) { return L + (std::log10(x) - lx0) / (lx1 - lx0) * (W - L - R); };
  auto py = [&](double y) { return H - B - (std::log10(y) - ly0) / (ly1 - ly0) * (H - T - B); };
  std::ofstream s(path);
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  for (double e = lx0; e <= lx1; ++e) {
    s << "<line x1='" << px(std::pow(10, e)) << "' y1='" << T << "' x2='" << px(std::pow(10, e)) << "' y2='"
      << H - B << "' stroke='#ddd'/><text x='" << px(std::pow(10, e)) - 12 << "' y='" << H - B + 16
      << "'>1e" << int(e) << "</text>\n";
  }
  for (double e = ly0; e <= ly1; ++e) {
    s << "<line x1='" << L << "' y1='" << py(std::pow(10, e)) << "' x2='" << W - R << "' y2='" << py(std::pow(10, e))
      << "' stroke='#ddd'/><text x='" << 8 << "' y='" << py(std::pow(10, e)) + 4 << "'>1e" << int(e)
      << " ns</text>\n";
  }
  s << "<text x='" << (W - R) / 2 << "' y='" << H - 10 << "'>primitives</text>\n"
    << "<text x='" << L << "' y='18'>GPU trace time per ray (log-log)</text>\n";
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  int c = 0;
  for (const auto& [f, rows] : families) {
    const char* col = colours[c % 8];
    s << "<polyline fill='none' stroke='" << col << "' stroke-width='2' points='";
    for (const Row& r : rows) s << px(double(r.prims)) << "," << py(r.nsPerRay) << " ";
    s << "'/>\n";
    for (const Row& r : rows) s << "<circle cx='" << px(double(r.prims)) << "' cy='" << py(r.nsPerRay) << "' r='3' fill='" << col << "'/>\n";
    s << "<text x='" << W - R + 10 << "' y='" << T + 16 * c << "' fill='" << col << "'>" << f << "</text>\n";
    ++c;
  }
  s << "</svg>\n";
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t w = 256, h = 256, repeat = 3;
  std::filesystem::path out = ".";
  std::filesystem::path shared = std::filesystem::path(CURTAIN_SOURCE_DIR) / ".." / "shared" / "scenes";
  const char* kTool = "bench_scaling";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size") {
      std::tie(w, h) = valueOrExit(kTool, parseSize(a, optionValue(kTool, argc, argv, i)));
    } else if (a == "--repeat") {
      repeat = valueOrExit(kTool, parseUnsigned(a, optionValue(kTool, argc, argv, i), 1, 1000));
    } else if (a == "--out") {
      out = optionValue(kTool, argc, argv, i);
    } else if (a == "--shared") {
      shared = optionValue(kTool, argc, argv, i);
    } else {
      std::fprintf(stderr, "%s: unknown option %s\n", kTool, a.c_str());
      return 2;
    }
  }
  std::map<std::string, std::vector<Row>> families;
  for (const auto& e : std::filesystem::directory_iterator(shared / "spd")) {
    std::string name = e.path().stem().string();
    if (e.path().extension() != ".nff" || name.find("-t") != std::string::npos) continue;
    size_t dash = name.find("-s");
    if (dash == std::string::npos) continue;
    families[name.substr(0, dash)].push_back(Row{name.substr(0, dash), e.path().string()});
  }
  auto ctx = vk::Context::create({});
  if (!ctx.ok()) {
    std::fprintf(stderr, "%s\n", ctx.error().message.c_str());
    return 1;
  }
  std::printf("device: %s, %ux%u, 1 spp per dispatch, median of %u, timing: %s\n",
              ctx.value()->deviceName().c_str(), w, h, repeat,
              ctx.value()->timestampPeriodNs() > 0 ? "timestamp queries" : "wall clock");
  std::printf("| file | primitives | BVH nodes | build s | SAH cost | ms/spp | ns/ray |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for (auto& [family, rows] : families) {
    for (Row& r : rows) {
      Result<Scene> s = loadScene(r.file);
      if (!s.ok()) continue;
      RenderOptions o;
      o.width = w;
      o.height = h;
      o.maxDepth = 5;
      auto renderer = Renderer::create(*ctx.value(), s.value(), o);
      if (!renderer.ok()) continue;
      Renderer& rr = *renderer.value();
      rr.addSamples(1);  // warm-up (pipeline, caches)
      std::vector<double> perRay, perSample;
      for (uint32_t k = 0; k < repeat; ++k) {
        uint64_t rays0 = rr.rayCounts().total();
        double g0 = rr.gpuSeconds();
        rr.addSamples(1);
        double t = rr.hasTimestamps() ? rr.gpuSeconds() - g0 : rr.lastDispatchSeconds();
        perSample.push_back(t);
        perRay.push_back(t / double(rr.rayCounts().total() - rays0) * 1e9);
      }
      std::sort(perRay.begin(), perRay.end());
      std::sort(perSample.begin(), perSample.end());
      r.prims = rr.bvh().stats.primitiveCount;
      r.nodes = rr.bvh().stats.nodeCount;
      r.buildSeconds = rr.bvh().stats.buildSeconds;
      r.sah = rr.bvh().stats.sahCost;
      r.nsPerRay = perRay[perRay.size() / 2];
      r.msPerSample = perSample[perSample.size() / 2] * 1e3;
    }
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.prims < b.prims; });
    rows.erase(std::remove_if(rows.begin(), rows.end(), [](const Row& r) { return r.prims == 0; }), rows.end());
    for (const Row& r : rows) {
      std::printf("| %s | %zu | %zu | %.4f | %.1f | %.1f | %.0f |\n",
                  std::filesystem::path(r.file).filename().c_str(), r.prims, r.nodes, r.buildSeconds,
                  r.sah, r.msPerSample, r.nsPerRay);
    }
  }
  std::printf("\n| family | sizes | primitives | exponent of ns/ray vs primitives |\n|---|---:|---|---:|\n");
  for (const auto& [family, rows] : families) {
    if (rows.empty()) continue;
    std::printf("| %s | %zu | %zu..%zu | %.3f |\n", family.c_str(), rows.size(), rows.front().prims,
                rows.back().prims, logLogSlope(rows));
  }
  std::filesystem::create_directories(out);
  writeSvg(out / "scaling.svg", families);
  std::printf("\nplot: %s\n", (out / "scaling.svg").c_str());
  return 0;
}
