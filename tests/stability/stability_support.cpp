#include "stability_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "core/sample_tables.h"
#include "oracle/analytic_scenes.h"
#include "support/test_support.h"

namespace curtain::test {

void reportCase(const std::string& name, const std::string& criterion, const std::string& figures,
                bool passed) {
  std::printf("[stability] %s: %s\n  criterion: %s\n  %s\n", name.c_str(),
              passed ? "PASS" : "FAIL", criterion.c_str(), figures.c_str());
  std::filesystem::path dir = outputDir("stability");
  std::filesystem::create_directories(dir / "cases");
  std::string stem = name;
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  {
    std::ofstream md(dir / "cases" / (stem + ".md"));
    md << "## " << name << " — " << (passed ? "PASS" : "**FAIL**") << "\n\n"
       << "- criterion: " << criterion << "\n- figures: " << figures << "\n\n";
  }
  std::vector<std::filesystem::path> parts;
  for (const auto& e : std::filesystem::directory_iterator(dir / "cases")) parts.push_back(e.path());
  std::sort(parts.begin(), parts.end());
  std::ofstream report(dir / "report.md");
  report << "# Stiff and extreme cases (issue 8)\n\n"
         << "Each case: no NaN or Inf in any pixel or accumulator, agreement with the "
            "double-precision oracle at the same samples, and its own named criterion. "
            "Written by test_stability; one section per case that has run.\n\n";
  for (const auto& p : parts) {
    std::ifstream in(p);
    report << in.rdbuf();
  }
}

RenderPair renderPair(vk::Context& ctx, const Scene& scene, uint32_t width, uint32_t height,
                      uint32_t spp, uint32_t maxDepth, bool withOracle) {
  RenderPair r;
  r.width = width;
  r.height = height;
  RenderOptions ro;
  ro.width = width;
  ro.height = height;
  ro.maxDepth = maxDepth;
  ro.seed = 1;
  auto renderer = Renderer::create(ctx, scene, ro);
  EXPECT_TRUE(renderer.ok()) << (renderer.ok() ? "" : renderer.error().message);
  if (!renderer.ok()) return r;
  // One sample per dispatch: both halves of the accumulation get samples (even and odd).
  for (uint32_t s = 0; s < spp; ++s) renderer.value()->addSamples(1);
  LinearImage img = renderer.value()->linearImage();
  for (const glm::vec3& p : img.pixels) {
    r.gpu.push_back(glm::dvec3(p));
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p[c])) ++r.nonFinite;
    }
  }
  ErrorEstimate e = renderer.value()->estimateError();
  if (!std::isfinite(e.rmse) || !std::isfinite(e.relMse)) ++r.nonFinite;
  r.rays = renderer.value()->rayCounts();
  if (withOracle) {
    oracle::TraceOptions to;
    to.maxDepth = maxDepth;
    to.minContribution = ro.minContribution;
    auto ref = oracle::renderImage(scene, width, height, spp,
                                   makeStratified02Table(gpu::SAMPLE_TABLE_SIZE, 1), 1, to);
    EXPECT_TRUE(ref.ok()) << (ref.ok() ? "" : ref.error().message);
    if (ref.ok()) {
      r.oracle = ref->pixels;
      r.oracleStats = ref->stats;
      r.diff = compareImages(r.gpu, r.oracle);
    }
  }
  return r;
}

size_t countAcnePixels(const RenderPair& r, bool requireSmooth) {
  size_t acne = 0;
  const int w = int(r.width), h = int(r.height);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double lo = INFINITY, hi = 0.0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
          const glm::dvec3& o = r.oracle[size_t(yy) * w + xx];
          double l = o.x + o.y + o.z;
          lo = std::min(lo, l);
          hi = std::max(hi, l);
        }
      }
      if (requireSmooth && hi > 1.5 * lo + 1e-4) continue;  // an edge in the reference
      const glm::dvec3& o = r.oracle[size_t(y) * w + x];
      const glm::dvec3& g = r.gpu[size_t(y) * w + x];
      double lo2 = o.x + o.y + o.z, lg = g.x + g.y + g.z;
      if (lg < 0.99 * lo2 - 1e-4) ++acne;
    }
  }
  return acne;
}

std::string describe(const RenderPair& r) {
  char buf[600];
  std::snprintf(
      buf, sizeof buf,
      "%ux%u: non-finite %zu; vs oracle %s; rays gpu/oracle reflected %llu/%llu "
      "refracted %llu/%llu shadow %llu/%llu; stack overflows %llu",
      r.width, r.height, r.nonFinite, describe(r.diff).c_str(),
      (unsigned long long)r.rays.reflected, (unsigned long long)r.oracleStats.reflectedRays,
      (unsigned long long)r.rays.refracted, (unsigned long long)r.oracleStats.refractedRays,
      (unsigned long long)r.rays.shadow, (unsigned long long)r.oracleStats.shadowRays,
      (unsigned long long)r.rays.stackOverflow);
  return buf;
}

Material glassMaterial(float ior, bool fresnel) {
  Material m = makeDiffuseMaterial(glm::vec3(0.0f), false);
  m.transmission = glm::vec3(1.0f);
  m.reflection = fresnel ? glm::vec3(1.0f) : glm::vec3(0.0f);
  m.ior = ior;
  m.flags = fresnel ? gpu::MATERIAL_FRESNEL_DIELECTRIC : 0u;
  return m;
}

Material mirrorMaterial(glm::vec3 reflection) {
  Material m = makeDiffuseMaterial(glm::vec3(0.0f), false);
  m.reflection = reflection;
  return m;
}

namespace {
uint32_t addMesh(Scene& scene, Mesh mesh) {
  scene.meshes.push_back(std::move(mesh));
  MeshInstance inst;
  inst.mesh = uint32_t(scene.meshes.size() - 1);
  scene.instances.push_back(inst);
  return inst.mesh;
}
}  // namespace

uint32_t addCube(Scene& scene, glm::vec3 c, float h, uint32_t material) {
  Mesh m;
  m.name = "cube";
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back(c + h * glm::vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  }
  // Faces as (a, b, c, d) counter-clockwise seen from outside.
  const uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    m.indices.insert(m.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
  }
  m.material = material;
  return addMesh(scene, m);
}

uint32_t addIcosphere(Scene& scene, glm::vec3 center, float radius, int subdivisions,
                      uint32_t material) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<glm::dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                               {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                               {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<uint32_t> idx = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4,
                               11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8,
                               3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (auto& p : v) p = glm::normalize(p);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(glm::normalize(v[a] + v[b]));
      return mid[key] = uint32_t(v.size() - 1);
    };
    std::vector<uint32_t> next;
    for (size_t i = 0; i < idx.size(); i += 3) {
      uint32_t a = idx[i], b = idx[i + 1], c = idx[i + 2];
      uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    idx = next;
  }
  Mesh m;
  m.name = "icosphere";
  for (const auto& p : v) m.positions.push_back(center + radius * glm::vec3(p));
  m.indices = idx;
  m.material = material;
  return addMesh(scene, m);
}

void addChecker(Scene& scene, float cx, float cz, float height, float size, int n, uint32_t a,
                uint32_t b) {
  float cell = size / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      glm::vec3 corner(cx - size / 2 + i * cell, height, cz - size / 2 + j * cell);
      // edgeU = +Z, edgeV = +X: normal cross(Z, X) = +Y.
      oracle::addQuad(scene, corner, glm::vec3(0, 0, cell), glm::vec3(cell, 0, 0),
                      (i + j) % 2 ? a : b);
    }
  }
}

}  // namespace curtain::test
