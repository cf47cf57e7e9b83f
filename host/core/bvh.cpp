#include "bvh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <type_traits>

namespace curtain {

namespace {

float halfArea(const Bounds3& b) {
  if (b.empty()) return 0.0f;
  glm::vec3 e = b.extent();
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

// Bounds of a disk (centre c, unit axis a, radius r): extent r * sqrt(1 - a_i^2) on each axis.
void extendDisk(Bounds3& b, glm::vec3 c, glm::vec3 a, float r) {
  glm::vec3 e = r * glm::sqrt(glm::max(glm::vec3(1.0f) - a * a, glm::vec3(0.0f)));
  b.extend(c - e);
  b.extend(c + e);
}

// A primitive reference being sorted into the tree: a whole primitive, or (after a spatial
// split) the part of a triangle inside `bounds`.
struct BuildPrim {
  Bounds3 bounds;
  glm::vec3 centroid;
  uint32_t ref;
};

Bounds3 intersectBounds(const Bounds3& a, const Bounds3& b) {
  return Bounds3{glm::max(a.min, b.min), glm::min(a.max, b.max)};
}

// Empty on any axis (Bounds3::empty looks at x only, enough for boxes grown from points; an
// intersection of two boxes can be inverted on y or z alone).
bool emptyOnAnAxis(const Bounds3& b) { return glm::any(glm::greaterThan(b.min, b.max)); }

// A float at or below (at or above) x: the bounds of clipped points are rounded outward.
float floatDown(double x) {
  float f = float(x);
  return double(f) > x ? std::nextafter(f, -INFINITY) : f;
}
float floatUp(double x) {
  float f = float(x);
  return double(f) < x ? std::nextafter(f, INFINITY) : f;
}

// The cheapest plane between bins by the SAH: the left part holds the references entering in
// bins < b, the right part those leaving in bins >= b (for object binning both are the bin's
// count); `extraLimit` bounds the references a plane may add (spatial splits' budget).
struct BinSweep {
  float cost = INFINITY;
  uint32_t split = 0;  // 0: no plane separates anything
  Bounds3 left, right;
};
BinSweep sweepBins(const std::vector<Bounds3>& bounds, const std::vector<uint32_t>& entering,
                   const std::vector<uint32_t>& leaving, uint32_t count, size_t extraLimit) {
  const uint32_t bins = uint32_t(bounds.size());
  std::vector<Bounds3> rightBounds(bins);
  std::vector<uint32_t> rightCount(bins, 0);
  Bounds3 acc;
  uint32_t n = 0;
  for (uint32_t b = bins - 1; b > 0; --b) {
    acc.extend(bounds[b]);
    n += leaving[b];
    rightBounds[b] = acc;
    rightCount[b] = n;
  }
  BinSweep best;
  acc = Bounds3{};
  n = 0;
  for (uint32_t b = 1; b < bins; ++b) {
    acc.extend(bounds[b - 1]);
    n += entering[b - 1];
    if (n == 0 || rightCount[b] == 0 || n + rightCount[b] - count > extraLimit) continue;
    const float cost = halfArea(acc) * float(n) + halfArea(rightBounds[b]) * float(rightCount[b]);
    if (cost < best.cost) best = BinSweep{cost, b, acc, rightBounds[b]};
  }
  return best;
}

class Builder {
 public:
  Builder(const GpuGeometry& geometry, const BvhBuildOptions& options, Bvh& out)
      : geometry_(geometry), options_(options), out_(out) {}

  Status build(std::vector<BuildPrim> prims) {
    out_.nodes.reserve(2 * prims.size() + 1);
    out_.nodes.push_back({});
    if (prims.empty()) {
      // An empty scene: one empty leaf whose inverted box no ray can enter.
      out_.nodes[0] = gpu::BvhNode{glm::vec3(1e30f), 0u, glm::vec3(-1e30f), 0u};
      return {};
    }
    Bounds3 root;
    for (const BuildPrim& p : prims) root.extend(p.bounds);
    rootArea_ = std::max(halfArea(root), 1e-30f);
    splitsLeft_ = size_t(double(options_.spatialSplitBudget) * double(prims.size()));
    out_.primRefs.reserve(prims.size() + splitsLeft_);
    return buildNode(0, std::move(prims), 0);
  }

 private:
  // Static triangles and cones are cut. A sphere's parts cost a whole test each and measured
  // worse trees (balls-s4 SAH 3.07 -> 4.01); moving primitives sweep their boxes.
  bool splittable(const BuildPrim& p) const {
    const uint32_t kind = p.ref >> gpu::PRIM_KIND_SHIFT;
    if (kind == gpu::PRIM_CONE) return true;
    return kind == gpu::PRIM_TRIANGLE && (geometry_.triangles[p.ref & gpu::PRIM_INDEX_MASK].flags >>
                                          gpu::TRIANGLE_MOTION_SHIFT) == 0;
  }

  // The box of the part of a cone (a frustum around the segment base-apex) between two planes on
  // `axis`: a surface point lies within r * sqrt(1 - a_axis^2) of the axis point at the same
  // parameter along that coordinate, so the part lies over the segment's parameters [t0, t1]
  // whose axis points are within that of the slab; its box is that sub-frustum's, widened by the
  // larger radius and padded as primitiveBounds pads.
  Bounds3 clipCone(const gpu::Cone& c, int axis, float lo, float hi) const {
    const glm::dvec3 b(c.base), d = glm::dvec3(c.apex) - b;
    const double len = glm::length(d);
    if (!(len > 0.0)) return Bounds3{};
    const glm::dvec3 a = d / len;
    const double r = std::max(c.baseRadius, c.apexRadius) * (1.0 + 1e-5);
    const double reach =
        r * std::sqrt(std::max(0.0, 1.0 - a[axis] * a[axis])) + 1e-6 * std::abs(b[axis]);
    double t0 = 0.0, t1 = 1.0;
    if (std::abs(d[axis]) > 0.0) {
      double u0 = (double(lo) - reach - b[axis]) / d[axis],
             u1 = (double(hi) + reach - b[axis]) / d[axis];
      if (u0 > u1) std::swap(u0, u1);
      t0 = std::max(t0, u0);
      t1 = std::min(t1, u1);
      if (t0 > t1) return Bounds3{};
    }
    Bounds3 box;
    for (double t : {t0, t1}) {
      const glm::dvec3 p = b + t * d;
      for (int i = 0; i < 3; ++i) {
        const double e =
            r * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i])) * (1.0 + 1e-6) + 1e-6 * std::abs(p[i]);
        box.min[i] = std::min(box.min[i], floatDown(p[i] - e));
        box.max[i] = std::max(box.max[i], floatUp(p[i] + e));
      }
    }
    return box;
  }

  // The part of reference p between the planes lo and hi on `axis`, bounded conservatively: a
  // static triangle is clipped (its polygon within the slab, computed in double and rounded
  // outward), a cone bounded by clipCone; other kinds, never cut, keep their box cut to the slab.
  // Real is double for the references a split makes and float for the binning that only estimates
  // their cost.
  template <typename Real>
  Bounds3 clip(const BuildPrim& p, int axis, float lo, float hi) const {
    using Vec = glm::vec<3, Real>;
    Bounds3 slab = p.bounds;
    slab.min[axis] = std::max(slab.min[axis], lo);
    slab.max[axis] = std::min(slab.max[axis], hi);
    if (emptyOnAnAxis(slab) || !splittable(p)) return slab;
    if ((p.ref >> gpu::PRIM_KIND_SHIFT) == gpu::PRIM_CONE) {
      return intersectBounds(clipCone(geometry_.cones[p.ref & gpu::PRIM_INDEX_MASK], axis, lo, hi),
                             slab);
    }
    const gpu::Triangle& t = geometry_.triangles[p.ref & gpu::PRIM_INDEX_MASK];
    const Vec v[3] = {Vec(t.v0), Vec(t.v1), Vec(t.v2)};
    Vec mn(INFINITY), mx(-INFINITY);
    for (int e = 0; e < 3; ++e) {
      const Vec a = v[e], b = v[(e + 1) % 3];
      if (a[axis] >= lo && a[axis] <= hi) {
        mn = glm::min(mn, a);
        mx = glm::max(mx, a);
      }
      for (Real plane : {Real(lo), Real(hi)}) {
        if ((a[axis] < plane && b[axis] > plane) || (a[axis] > plane && b[axis] < plane)) {
          Vec q = a + (plane - a[axis]) / (b[axis] - a[axis]) * (b - a);
          q[axis] = plane;
          mn = glm::min(mn, q);
          mx = glm::max(mx, q);
        }
      }
    }
    if (!(mn.x <= mx.x)) return Bounds3{};
    Bounds3 c;
    for (int i = 0; i < 3; ++i) {
      if constexpr (std::is_same_v<Real, double>) {
        c.min[i] = floatDown(mn[i]);
        c.max[i] = floatUp(mx[i]);
      } else {
        c.min[i] = mn[i];
        c.max[i] = mx[i];
      }
    }
    return intersectBounds(c, slab);
  }

  Status makeLeaf(uint32_t nodeIndex, const Bounds3& bounds, const std::vector<BuildPrim>& prims) {
    const uint32_t first = uint32_t(out_.primRefs.size());
    for (const BuildPrim& p : prims) out_.primRefs.push_back(p.ref);
    out_.nodes[nodeIndex] = gpu::BvhNode{bounds.min, first, bounds.max, uint32_t(prims.size())};
    return {};
  }

  Status buildNode(uint32_t nodeIndex, std::vector<BuildPrim> prims, uint32_t depth) {
    Bounds3 bounds, centroidBounds;
    for (const BuildPrim& p : prims) {
      bounds.extend(p.bounds);
      centroidBounds.extend(p.centroid);
    }
    out_.stats.maxDepth = std::max(out_.stats.maxDepth, depth);
    const uint32_t count = uint32_t(prims.size());
    if (count == 1) return makeLeaf(nodeIndex, bounds, prims);

    // Binned SAH on each axis (Wald 2007 bins only the widest; Embree, like pbrt, tries all
    // three and keeps the cheapest split).
    const glm::vec3 extent = centroidBounds.extent();
    const uint32_t bins = options_.binCount;
    auto binOf = [&](const BuildPrim& p, int axis) {
      const float scale = float(bins) / extent[axis];
      int b = int((p.centroid[axis] - centroidBounds.min[axis]) * scale);
      return uint32_t(std::clamp(b, 0, int(bins) - 1));
    };
    float bestCost = INFINITY;
    int bestAxis = -1;
    uint32_t bestSplit = 0;
    Bounds3 bestLeft, bestRight;
    std::vector<Bounds3> binBounds(bins);
    std::vector<uint32_t> binCounts(bins);
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0f)) continue;
      std::fill(binBounds.begin(), binBounds.end(), Bounds3{});
      std::fill(binCounts.begin(), binCounts.end(), 0u);
      for (const BuildPrim& p : prims) {
        const uint32_t b = binOf(p, axis);
        binBounds[b].extend(p.bounds);
        ++binCounts[b];
      }
      const BinSweep sweep = sweepBins(binBounds, binCounts, binCounts, count, 0);
      if (sweep.cost < bestCost) {
        bestCost = sweep.cost;
        bestAxis = axis;
        bestSplit = sweep.split;
        bestLeft = sweep.left;
        bestRight = sweep.right;
      }
    }

    // Spatial splits (Stich, Friedrich & Dietrich 2009, "Spatial Splits in Bounding Volume
    // Hierarchies"): where the object split's children overlap, planes through the node's box
    // that cut references in two, each part with its own clipped box. Tried only while the
    // reference budget lasts and the overlap is a noticeable part of the scene (their alpha).
    int spatialAxis = -1;
    float spatialPlane = 0.0f;
    const Bounds3 overlap = intersectBounds(bestLeft, bestRight);
    if (splitsLeft_ > 0 && bestAxis >= 0 && !overlap.empty() &&
        halfArea(overlap) > options_.spatialSplitOverlap * rootArea_) {
      std::vector<Bounds3> sBounds(bins);
      std::vector<uint32_t> entries(bins), exits(bins);
      for (int axis = 0; axis < 3; ++axis) {
        const float lo = bounds.min[axis], width = (bounds.max[axis] - lo) / float(bins);
        if (!(width > 0.0f)) continue;
        auto binAt = [&](float x) {
          return uint32_t(std::clamp(int((x - lo) / width), 0, int(bins) - 1));
        };
        auto planeAt = [&](uint32_t b) { return lo + float(b) * width; };
        std::fill(sBounds.begin(), sBounds.end(), Bounds3{});
        std::fill(entries.begin(), entries.end(), 0u);
        std::fill(exits.begin(), exits.end(), 0u);
        for (const BuildPrim& p : prims) {
          // An unsplittable reference goes whole to the side of its centroid.
          const bool whole = !splittable(p);
          const uint32_t b0 = binAt(whole ? p.centroid[axis] : p.bounds.min[axis]);
          const uint32_t b1 = whole ? b0 : binAt(p.bounds.max[axis]);
          ++entries[b0];
          ++exits[b1];
          if (b0 == b1) {
            sBounds[b0].extend(p.bounds);
            continue;
          }
          for (uint32_t b = b0; b <= b1; ++b) {
            const float pl = b == b0 ? -INFINITY : planeAt(b);
            const float ph = b == b1 ? INFINITY : planeAt(b + 1);
            sBounds[b].extend(clip<float>(p, axis, pl, ph));
          }
        }
        const BinSweep sweep = sweepBins(sBounds, entries, exits, count, splitsLeft_);
        if (sweep.cost < bestCost) {
          bestCost = sweep.cost;
          spatialAxis = axis;
          spatialPlane = planeAt(sweep.split);
        }
      }
    }

    const float splitCost = options_.traversalCost + bestCost / std::max(halfArea(bounds), 1e-30f);
    const bool split = bestAxis >= 0 && (splitCost < float(count) || count > options_.maxLeafSize);
    if (!split && count <= options_.maxLeafSize) return makeLeaf(nodeIndex, bounds, prims);

    std::vector<BuildPrim> left, right;
    if (split && spatialAxis >= 0) {
      for (const BuildPrim& p : prims) {
        if (!splittable(p)) {
          (p.centroid[spatialAxis] < spatialPlane ? left : right).push_back(p);
        } else if (p.bounds.max[spatialAxis] <= spatialPlane) {
          left.push_back(p);
        } else if (p.bounds.min[spatialAxis] >= spatialPlane) {
          right.push_back(p);
        } else {
          const Bounds3 l = clip<double>(p, spatialAxis, -INFINITY, spatialPlane);
          const Bounds3 r = clip<double>(p, spatialAxis, spatialPlane, INFINITY);
          if (!emptyOnAnAxis(l)) left.push_back(BuildPrim{l, l.center(), p.ref});
          if (!emptyOnAnAxis(r)) right.push_back(BuildPrim{r, r.center(), p.ref});
        }
      }
      if (left.empty() || right.empty()) {
        left.clear();
        right.clear();
      } else {
        splitsLeft_ -= std::min(splitsLeft_, left.size() + right.size() - count);
      }
    }
    if (left.empty() && split) {
      for (const BuildPrim& p : prims) (binOf(p, bestAxis) < bestSplit ? left : right).push_back(p);
    }
    if (left.empty() || right.empty()) {
      // All centroids coincide (or binning could not separate them): split by index so that
      // the recursion always makes progress.
      left.assign(prims.begin(), prims.begin() + count / 2);
      right.assign(prims.begin() + count / 2, prims.end());
    }
    prims = {};
    if (depth + 1 > options_.maxDepth) {
      return Error{"BVH: the tree needs more than " + std::to_string(options_.maxDepth) +
                   " levels (traversal stack size " + std::to_string(gpu::BVH_STACK_SIZE) +
                   "); the scene has too many primitives in one place"};
    }
    uint32_t leftNode = uint32_t(out_.nodes.size());
    out_.nodes.push_back({});
    out_.nodes.push_back({});
    out_.nodes[nodeIndex] = gpu::BvhNode{bounds.min, leftNode, bounds.max, 0u};
    CURTAIN_TRY(buildNode(leftNode, std::move(left), depth + 1));
    CURTAIN_TRY(buildNode(leftNode + 1, std::move(right), depth + 1));
    return {};
  }

  const GpuGeometry& geometry_;
  const BvhBuildOptions& options_;
  Bvh& out_;
  float rootArea_ = 1.0f;
  size_t splitsLeft_ = 0;  // references spatial splits may still add
};

void computeStats(Bvh& bvh, const BvhBuildOptions& options) {
  BvhStats& s = bvh.stats;
  s.nodeCount = bvh.nodes.size();
  s.referenceCount = bvh.primRefs.size();
  const auto area = [](const gpu::BvhNode& n) {
    return halfArea(Bounds3{n.boundsMin, n.boundsMax});
  };
  const float rootArea = std::max(area(bvh.nodes[0]), 1e-30f);
  double cost = 0.0;
  s.minLeafSize = UINT32_MAX;
  for (const gpu::BvhNode& n : bvh.nodes) {
    double rel = area(n) / rootArea;
    if (n.primCount > 0) {
      ++s.leafCount;
      cost += rel * n.primCount;
      s.minLeafSize = std::min(s.minLeafSize, n.primCount);
      s.maxLeafSize = std::max(s.maxLeafSize, n.primCount);
    } else {
      cost += rel * options.traversalCost;
    }
  }
  if (s.leafCount == 0) s.minLeafSize = 0;
  s.sahCost = cost;
  s.meanLeafSize = s.leafCount ? double(s.referenceCount) / double(s.leafCount) : 0.0;
}

// Surface area of one primitive (a flat triangle's two sides; a cone's lateral surface). By
// Cauchy's formula a random line that meets a box meets a convex body inside it with probability
// area(body) / area(box).
double primitiveArea(const GpuGeometry& g, uint32_t primRef) {
  const uint32_t kind = primRef >> gpu::PRIM_KIND_SHIFT;
  const uint32_t index = primRef & gpu::PRIM_INDEX_MASK;
  if (kind == gpu::PRIM_TRIANGLE) {
    const gpu::Triangle& t = g.triangles[index];
    return glm::length(glm::cross(glm::dvec3(t.v1 - t.v0), glm::dvec3(t.v2 - t.v0)));
  }
  if (kind == gpu::PRIM_SPHERE)
    return 4.0 * M_PI * double(g.spheres[index].radius) * g.spheres[index].radius;
  if (kind == gpu::PRIM_CONE) {
    const gpu::Cone& c = g.cones[index];
    const double h = glm::length(glm::dvec3(c.apex - c.base)),
                 dr = double(c.baseRadius) - c.apexRadius;
    return M_PI * (double(c.baseRadius) + c.apexRadius) * std::sqrt(h * h + dr * dr);
  }
  return INFINITY;  // a height field: assume it stops every ray that enters its box
}

// Fills bvh.occlusionPriority bottom-up: for node N, the chance p(N) that a ray entering its box
// hits something (in a leaf, 1 - the product of each reference's chance to be missed, area /
// box area each; in an interior node, 1 - the chance to miss both children, each entered with
// the ratio of box areas), and its expected cost C(N) for such a ray (the SAH recursion: a leaf
// costs its tests, an interior node one step plus its children's costs weighted by the chance
// of entering them); priority p / C. Treating the parts as independent is the approximation.
void computeOcclusionPriority(const GpuGeometry& g, Bvh& bvh, float traversalCost) {
  const size_t n = bvh.nodes.size();
  std::vector<double> hit(n, 0.0), cost(n, 0.0);
  bvh.occlusionPriority.assign(n, 0.0f);
  auto boxArea = [&](uint32_t i) {
    const gpu::BvhNode& node = bvh.nodes[i];
    return std::max(double(halfArea(Bounds3{node.boundsMin, node.boundsMax})) * 2.0, 1e-300);
  };
  // Children are stored after their parent, so a reverse sweep sees them first.
  for (size_t i = n; i-- > 0;) {
    const gpu::BvhNode& node = bvh.nodes[i];
    const double box = boxArea(uint32_t(i));
    if (node.primCount > 0) {
      double miss = 1.0;
      for (uint32_t k = 0; k < node.primCount; ++k) {
        miss *= 1.0 - std::min(1.0, primitiveArea(g, bvh.primRefs[node.leftOrFirst + k]) / box);
      }
      hit[i] = 1.0 - miss;
      cost[i] = double(node.primCount);
    } else if (node.boundsMin.x <= node.boundsMax.x) {
      const uint32_t l = node.leftOrFirst, r = l + 1;
      const double ql = std::min(1.0, boxArea(l) / box), qr = std::min(1.0, boxArea(r) / box);
      hit[i] = 1.0 - (1.0 - ql * hit[l]) * (1.0 - qr * hit[r]);
      cost[i] = traversalCost + ql * cost[l] + qr * cost[r];
    }
    bvh.occlusionPriority[i] = cost[i] > 0.0 ? float(hit[i] / cost[i]) : 0.0f;
  }
}

}  // namespace

Bounds3 primitiveBounds(const GpuGeometry& g, uint32_t primRef) {
  const uint32_t kind = primRef >> gpu::PRIM_KIND_SHIFT;
  const uint32_t index = primRef & gpu::PRIM_INDEX_MASK;
  Bounds3 b;
  // A moving primitive is bounded by the union of its bounds at every key: between two keys each
  // vertex (a sphere's centre and radius) moves linearly, so it stays inside their union.
  if (kind == gpu::PRIM_TRIANGLE) {
    const gpu::Triangle& t = g.triangles[index];
    b.extend(t.v0);
    b.extend(t.v1);
    b.extend(t.v2);
    const uint32_t segments = t.flags >> gpu::TRIANGLE_MOTION_SHIFT;
    if (segments > 0) {
      for (uint32_t k = 0; k < segments; ++k) {
        const gpu::TriangleMotion& m = g.triangleMotion[t.motionFirstKey + k];
        b.extend(t.v0 + m.d0);
        b.extend(t.v1 + m.d1);
        b.extend(t.v2 + m.d2);
      }
      // The shader computes v + mix(d_s, d_s+1, f) in float, |d| <= twice the bounds' magnitude:
      // pad by a few of its ulps.
      glm::vec3 pad = 1e-6f * glm::max(glm::abs(b.min), glm::abs(b.max));
      b.min -= pad;
      b.max += pad;
    }
  } else if (kind == gpu::PRIM_SPHERE) {
    const gpu::Sphere& s = g.spheres[index];
    const uint32_t segments = s.motion >> gpu::SPHERE_MOTION_SHIFT;
    const uint32_t first = s.motion & gpu::SPHERE_MOTION_FIRST_MASK;
    for (uint32_t k = 0; k <= segments; ++k) {
      const gpu::SphereMotion key =
          k == 0 ? gpu::SphereMotion{glm::vec3(0.0f), s.radius} : g.sphereMotion[first + k - 1];
      const glm::vec3 c = s.center + key.offset;
      // Pad by a relative 1e-6 so that float rounding of centre +- radius never clips the surface.
      glm::vec3 rr(key.radius * (1.0f + 1e-6f) + 1e-6f * glm::length(c));
      rr += 1e-6f * (glm::abs(c) + glm::abs(key.offset));
      b.extend(c - rr);
      b.extend(c + rr);
    }
  } else if (kind == gpu::PRIM_CONE) {
    const gpu::Cone& c = g.cones[index];
    glm::vec3 axis = c.apex - c.base;
    float len = glm::length(axis);
    glm::vec3 a = len > 0.0f ? axis / len : glm::vec3(0.0f, 1.0f, 0.0f);
    extendDisk(b, c.base, a, c.baseRadius * (1.0f + 1e-6f));
    extendDisk(b, c.apex, a, c.apexRadius * (1.0f + 1e-6f));
    // c +- e rounds to the nearest float, which may fall inside the surface: pad by a few ulps of
    // the coordinates, as for spheres (a padding of the radius alone is smaller than one ulp of
    // a coordinate far from the origin).
    const glm::vec3 pad = 1e-6f * glm::max(glm::abs(b.min), glm::abs(b.max));
    b.min -= pad;
    b.max += pad;
  } else if (kind == gpu::PRIM_HEIGHTFIELD) {
    // One leaf primitive per field: its walk is its own acceleration structure.
    const gpu::Heightfield& h = g.heightfields[index];
    b.extend(h.boundsMin);
    b.extend(h.boundsMax);
  }
  return b;
}

Result<Bvh> buildBinnedSahBvh(const GpuGeometry& g, const BvhBuildOptions& options) {
  auto start = std::chrono::steady_clock::now();
  std::vector<BuildPrim> prims;
  prims.reserve(g.triangles.size() + g.spheres.size() + g.cones.size());
  auto add = [&](uint32_t kind, uint32_t index) {
    uint32_t ref = (kind << gpu::PRIM_KIND_SHIFT) | index;
    Bounds3 b = primitiveBounds(g, ref);
    prims.push_back(BuildPrim{b, b.center(), ref});
  };
  for (uint32_t i = 0; i < g.triangles.size(); ++i) {
    if (!isDegenerate(g.triangles[i])) add(gpu::PRIM_TRIANGLE, i);
  }
  for (uint32_t i = 0; i < g.spheres.size(); ++i) add(gpu::PRIM_SPHERE, i);
  for (uint32_t i = 0; i < g.cones.size(); ++i) add(gpu::PRIM_CONE, i);
  for (uint32_t i = 0; i < g.heightfields.size(); ++i) add(gpu::PRIM_HEIGHTFIELD, i);
  if (prims.size() > gpu::PRIM_INDEX_MASK) {
    return Error{"BVH: " + std::to_string(prims.size()) + " primitives exceed the limit of " +
                 std::to_string(gpu::PRIM_INDEX_MASK)};
  }
  // The traversal packs (leftOrFirst, primCount) into one word (shared/config.h).
  if (options.maxLeafSize == 0 ||
      options.maxLeafSize > (0xFFFFFFFFu >> gpu::BVH_PACKED_COUNT_SHIFT)) {
    return Error{"BVH: the largest leaf size must be 1 to " +
                 std::to_string(0xFFFFFFFFu >> gpu::BVH_PACKED_COUNT_SHIFT) + ", not " +
                 std::to_string(options.maxLeafSize)};
  }
  if (!(options.spatialSplitBudget >= 0.0f && options.spatialSplitBudget <= 16.0f)) {
    return Error{"BVH: the spatial split budget must be 0 to 16 extra references per primitive"};
  }
  Bvh bvh;
  bvh.stats.primitiveCount = prims.size();
  Builder builder(g, options, bvh);
  CURTAIN_TRY(builder.build(std::move(prims)));
  if (bvh.nodes.size() > gpu::BVH_PACKED_FIRST_MASK ||
      bvh.primRefs.size() > gpu::BVH_PACKED_FIRST_MASK) {
    return Error{"BVH: " + std::to_string(bvh.nodes.size()) + " nodes or " +
                 std::to_string(bvh.primRefs.size()) +
                 " primitive references exceed the traversal's limit of " +
                 std::to_string(gpu::BVH_PACKED_FIRST_MASK)};
  }
  computeStats(bvh, options);
  computeOcclusionPriority(g, bvh, options.traversalCost);
  bvh.stats.buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return bvh;
}

}  // namespace curtain
