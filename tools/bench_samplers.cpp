// Sample-generator throughput (host/core/sampling), against the lecture's figures for 2D
// Poisson disk generation: ~200k samples/s for sequential boundary sampling (Dunbar & Humphreys
// 2006) and hierarchical dart throwing (White et al. 2007, 210k/s), and Wei 2008's parallel GPU
// algorithm (4000k/s in 2D, 550k/s in 3D, 43k/s in 4D). Single-threaded; the median of a few
// runs. Usage: bench_samplers [repeats]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "core/parse_number.h"
#include "core/sampling/best_candidate.h"
#include "core/sampling/pcg32.h"
#include "core/sampling/pmj02.h"
#include "core/sampling/poisson_disk.h"
#include "core/sampling/void_and_cluster.h"
#include "tool_options.h"

using namespace curtain::sampling;
using curtain::tools::valueOrExit;
using curtain::parseUnsigned;

namespace {

struct Row {
  std::string name;
  uint32_t dims;
  double samples;
  double seconds;
  double reference;  // lecture's samples/s, 0 when it has none
  std::string note;
};

// Median time of `repeats` calls; the call returns the number of samples it made.
std::pair<double, double> measure(int repeats, const std::function<double(uint32_t)>& f) {
  std::vector<double> times;
  double samples = 0.0;
  for (int r = 0; r < repeats; ++r) {
    auto start = std::chrono::steady_clock::now();
    samples = f(uint32_t(r + 1));
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return {samples, times[times.size() / 2]};
}

double ballVolume(uint32_t d) {
  return d == 2 ? std::numbers::pi : d == 3 ? 4.0 / 3.0 * std::numbers::pi
                                            : std::numbers::pi * std::numbers::pi / 2.0;
}

}  // namespace

int main(int argc, char** argv) {
  // bench_samplers [REPEATS]: timing repetitions per row (default 3).
  const uint32_t repeats =
      argc > 1 ? valueOrExit("bench_samplers", parseUnsigned("REPEATS", argv[1], 1, 1000)) : 3u;
  std::vector<Row> rows;
  auto add = [&](std::string name, uint32_t dims, double reference, std::string note,
                 const std::function<double(uint32_t)>& f) {
    auto [samples, seconds] = measure(int(repeats), f);
    rows.push_back({std::move(name), dims, samples, seconds, reference, std::move(note)});
  };

  for (uint32_t d : {2u, 3u, 4u}) {
    add("random (PCG32)", d, 0, "", [d](uint32_t s) { return double(randomPoints(d, 1u << 20, s).count); });
  }
  add("PMJ02", 2, 0, "", [](uint32_t s) { return double(pmj02(1u << 16, s).count); });
  add("PMJ02 padded", 4, 0, "2 independent pairs",
      [](uint32_t s) { return double(pmj02Padded(4, 1u << 16, s).count); });

  const double lectureSequential2D = 200e3, wei[5] = {0, 0, 4000e3, 550e3, 43e3};
  for (uint32_t d : {2u, 3u, 4u}) {
    double radius = d == 2 ? 0.0025 : d == 3 ? 0.03 : 0.1;
    for (bool fill : {false, true}) {
      double density = 0.0;
      PoissonDiskOptions options;
      options.dims = d;
      options.radius = radius;
      options.fillGaps = fill;
      add(std::string("Bridson Poisson") + (fill ? " + gap fill" : ""), d,
          d == 2 ? lectureSequential2D : wei[d], "", [&](uint32_t s) {
            SampleTable t = poissonDisk(options, s);
            density = t.count * ballVolume(d) * std::pow(radius / 2.0, d);
            return double(t.count);
          });
      char note[96];
      std::snprintf(note, sizeof note, "r=%.4g, packing density %.3f%s", radius, density,
                    d == 2 ? "" : " (ref: Wei 2008 GPU)");
      rows.back().note = note;
    }
  }

  add("best-candidate square", 2, 0, "q=10, 4096 pts",
      [](uint32_t s) { return double(bestCandidateSquare(4096, s).count); });
  add("best-candidate disk", 2, 0, "q=10, 2048 pts",
      [](uint32_t s) { return double(bestCandidateDisk(2048, s).count); });
  add("best-candidate sphere", 3, 0, "q=10, 2048 pts",
      [](uint32_t s) { return double(bestCandidateSphere(2048, s).count); });
  add("best-candidate hemisphere", 3, 0, "uniform, q=10, 2048 pts", [](uint32_t s) {
    return double(bestCandidateHemisphere(2048, s, HemisphereWeighting::Uniform).count);
  });
  add("void-and-cluster 64x64", 2, 0, "pixels/s", [](uint32_t s) {
    return double(voidAndCluster(64, 64, s).ranks.size());
  });
  add("void-and-cluster 128x128", 2, 0, "pixels/s", [](uint32_t s) {
    return double(voidAndCluster(128, 128, s).ranks.size());
  });

  std::printf("%-28s %4s %10s %10s %14s %12s  %s\n", "generator", "dims", "samples", "time [ms]",
              "samples/s", "vs lecture", "notes");
  for (const Row& r : rows) {
    double rate = r.samples / r.seconds;
    char versus[32] = "";
    if (r.reference > 0) std::snprintf(versus, sizeof versus, "%.2fx", rate / r.reference);
    std::printf("%-28s %4u %10.0f %10.2f %14.0f %12s  %s\n", r.name.c_str(), r.dims, r.samples,
                r.seconds * 1e3, rate, versus, r.note.c_str());
  }
  std::printf("\nLecture: sequential 2D Poisson disk ~200k samples/s (Dunbar & Humphreys 2006);"
              " parallel (Wei 2008): 2D 4000k, 3D 550k, 4D 43k samples/s.\n");
  return 0;
}
