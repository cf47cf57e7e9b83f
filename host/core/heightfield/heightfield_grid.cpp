#include "heightfield_grid.h"

#include <algorithm>
#include <cmath>

namespace curtain {

Status validateHeightfield(const HeightfieldDesc& h, size_t materialCount, const std::string& where) {
  auto fail = [&](const std::string& what) { return Status(makeError(where, what)); };
  if (h.width < 2 || h.height < 2) {
    return fail("a height field needs at least 2 x 2 samples, got " + std::to_string(h.width) +
                " x " + std::to_string(h.height));
  }
  if (h.width > kMaxHeightfieldSide || h.height > kMaxHeightfieldSide) {
    return fail(std::to_string(h.width) + " x " + std::to_string(h.height) +
                " samples exceed the limit of " + std::to_string(kMaxHeightfieldSide) + " per side");
  }
  if (h.heights.size() != size_t(h.width) * h.height) {
    return fail(std::to_string(h.heights.size()) + " heights for " + std::to_string(h.width) +
                " x " + std::to_string(h.height) + " samples");
  }
  for (size_t i = 0; i < h.heights.size(); ++i) {
    if (!std::isfinite(h.heights[i])) {
      return fail("height " + std::to_string(i) + " (x " + std::to_string(i % h.width) + ", z " +
                  std::to_string(i / h.width) + ") is not finite");
    }
  }
  if (!std::isfinite(h.origin.x) || !std::isfinite(h.origin.y) || !std::isfinite(h.origin.z)) {
    return fail("origin is not finite");
  }
  if (!(h.extent.x > 0.0f && h.extent.y > 0.0f) || !std::isfinite(h.extent.x) ||
      !std::isfinite(h.extent.y)) {
    return fail("extent must be two positive numbers");
  }
  if (!std::isfinite(h.heightScale)) return fail("heightScale is not finite");
  if (h.material >= materialCount) {
    return fail("material " + std::to_string(h.material) + " out of range (" +
                std::to_string(materialCount) + " materials)");
  }
  return {};
}

double heightfieldSampleY(const HeightfieldDesc& h, uint32_t x, uint32_t z) {
  return double(h.origin.y) + double(h.heightScale) * double(h.heights[size_t(z) * h.width + x]);
}

Bounds3 heightfieldBounds(const HeightfieldDesc& h) {
  Bounds3 b;
  float lo = h.origin.y, hi = h.origin.y;
  if (!h.heights.empty()) {
    auto [mn, mx] = std::minmax_element(h.heights.begin(), h.heights.end());
    const float a = h.origin.y + h.heightScale * *mn, c = h.origin.y + h.heightScale * *mx;
    lo = std::min(a, c);
    hi = std::max(a, c);
  }
  b.extend(glm::vec3(h.origin.x, lo, h.origin.z));
  b.extend(glm::vec3(h.origin.x + h.extent.x, hi, h.origin.z + h.extent.y));
  return b;
}

MinMaxQuadtree buildMinMaxQuadtree(const std::vector<float>& heights, uint32_t cellsX, uint32_t cellsZ) {
  MinMaxQuadtree q;
  q.cellsX = cellsX;
  q.cellsZ = cellsZ;
  const uint32_t rowLength = cellsX + 1;
  q.levelOffset.push_back(0);
  q.ranges.reserve(size_t(cellsX) * cellsZ * 4 / 3 + 16);
  for (uint32_t z = 0; z < cellsZ; ++z) {
    for (uint32_t x = 0; x < cellsX; ++x) {
      const size_t i = size_t(z) * rowLength + x;
      const float a = heights[i], b = heights[i + 1], c = heights[i + rowLength],
                  d = heights[i + rowLength + 1];
      // A bilinear patch is linear along every axis-parallel line, so its extremes over the cell
      // are at the corners: the corner range bounds the surface exactly.
      q.ranges.push_back({std::min({a, b, c, d}), std::max({a, b, c, d})});
    }
  }
  uint32_t level = 0;
  while (q.levelWidth(level) > 1 || q.levelHeight(level) > 1) {
    const uint32_t w = q.levelWidth(level), hgt = q.levelHeight(level);
    const uint32_t nw = q.levelWidth(level + 1), nh = q.levelHeight(level + 1);
    const uint32_t base = q.levelOffset[level];
    q.levelOffset.push_back(uint32_t(q.ranges.size()));
    for (uint32_t z = 0; z < nh; ++z) {
      for (uint32_t x = 0; x < nw; ++x) {
        glm::vec2 r(INFINITY, -INFINITY);
        for (uint32_t dz = 0; dz < 2; ++dz) {
          for (uint32_t dx = 0; dx < 2; ++dx) {
            const uint32_t cx = 2 * x + dx, cz = 2 * z + dz;
            if (cx >= w || cz >= hgt) continue;
            const glm::vec2 c = q.ranges[base + size_t(cz) * w + cx];
            r = glm::vec2(std::min(r.x, c.x), std::max(r.y, c.y));
          }
        }
        q.ranges.push_back(r);
      }
    }
    ++level;
  }
  return q;
}

void appendGpuHeightfield(const HeightfieldDesc& h, std::vector<gpu::Heightfield>& fields,
                          std::vector<float>& heights, std::vector<glm::vec2>& minMax,
                          const glm::dvec3& worldOrigin) {
  CURTAIN_CHECK_EQ(h.heights.size(), size_t(h.width) * h.height);
  CURTAIN_CHECK(h.width >= 2 && h.height >= 2);
  gpu::Heightfield f{};
  const glm::dvec3& o = worldOrigin;
  f.origin = glm::vec3(glm::dvec3(h.origin) - o);
  f.width = h.width;
  f.height = h.height;
  f.heightOffset = uint32_t(heights.size());
  f.cellSize = glm::vec2(float(double(h.extent.x) / (h.width - 1)),
                         float(double(h.extent.y) / (h.height - 1)));
  f.material = h.material;
  f.flags = h.minMaxQuadtree ? 0u : gpu::HEIGHTFIELD_NO_QUADTREE;
  std::vector<float> world(h.heights.size());
  for (uint32_t z = 0; z < h.height; ++z) {
    for (uint32_t x = 0; x < h.width; ++x) {
      world[size_t(z) * h.width + x] = float(heightfieldSampleY(h, x, z) - o.y);
    }
  }
  MinMaxQuadtree q = buildMinMaxQuadtree(world, h.width - 1, h.height - 1);
  CURTAIN_CHECK_LE(q.levelOffset.size(), size_t(gpu::HEIGHTFIELD_MAX_LEVELS));
  f.levels = uint32_t(q.levelOffset.size());
  const uint32_t base = uint32_t(minMax.size());
  for (size_t k = 0; k < q.levelOffset.size(); ++k) f.levelOffset[k] = base + q.levelOffset[k];
  // The top block's range is the field's exact height range; the box is padded by a relative
  // 1e-6 so that float rounding of the clip against it never cuts the surface.
  const glm::vec2 all = q.ranges.back();
  const glm::vec3 lo(f.origin.x, all.x, f.origin.z);
  const glm::vec3 hi(float(double(h.origin.x) + double(h.extent.x) - o.x), all.y,
                     float(double(h.origin.z) + double(h.extent.y) - o.z));
  const glm::vec3 pad = 1e-6f * glm::max(glm::max(glm::abs(lo), glm::abs(hi)), glm::vec3(1e-30f));
  f.boundsMin = lo - pad;
  f.boundsMax = hi + pad;
  heights.insert(heights.end(), world.begin(), world.end());
  minMax.insert(minMax.end(), q.ranges.begin(), q.ranges.end());
  fields.push_back(f);
}

}  // namespace curtain
