#include "bvh_builder.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <span>
#include <thread>

#include "bvh_triangle_bins.h"
#include "primitives/bounds_rounding.h"
#include "primitives/primitive_kind.h"

namespace curtain {

namespace {

// A spatial-split budget larger than any number of references a subtree can add: the budget of a
// subtree built before the references its predecessors add are known.
constexpr size_t kUnlimitedBudget = SIZE_MAX / 4;
// Both children of a node need at least this many references for the second to go to a free
// thread.
constexpr size_t kParallelGrain = 2048;

size_t saturatingAdd(size_t a, size_t b) { return b > SIZE_MAX - a ? SIZE_MAX : a + b; }

// One thread's share of the tree: nodes[0] is the subtree's root, its descendants follow in the
// serial build's order (children in pairs, the left child's descendants before the right's),
// child and reference indices local to these arrays.
struct Subtree {
  std::vector<BvhNode> nodes;
  std::vector<uint32_t> refs;
  uint32_t maxDepth = 0;
  size_t used = 0;    // references its spatial splits added
  size_t needed = 0;  // with at least this budget, the serial build makes the same decisions
  bool abandoned = false;  // speculative, and its budget turned out too small: left unfinished
  Status status;
};

// Where a speculative subtree learns the most budget it can still be given: it abandons its
// work once it needs more than `*limit - offset` (only an early exit: the subtree is built again
// with its real budget either way).
struct BudgetLimit {
  const std::atomic<size_t>* limit = nullptr;  // null: the budget is known
  size_t offset = 0;
  bool exceeded(size_t needed) const {
    return limit && saturatingAdd(offset, needed) > limit->load(std::memory_order_relaxed);
  }
};

// Threads free to take a subtree (the caller's own thread holds one token of options.threads).
class ThreadTokens {
 public:
  explicit ThreadTokens(int free) : free_(free) {}
  bool tryTake() {
    int f = free_.load();
    while (f > 0) {
      if (free_.compare_exchange_weak(f, f - 1)) return true;
    }
    return false;
  }
  void give() { free_.fetch_add(1); }
  void take() { free_.fetch_sub(1); }

 private:
  std::atomic<int> free_;
};

// What every subtree builder of one build reads.
struct BuildContext {
  const GpuGeometry* geometry;
  const BvhBuildOptions& options;
  std::span<const PrimitiveKindOps> kinds;
  float rootArea;
  bool spatialSplits;  // a geometry and a budget above 0
  ThreadTokens& tokens;
};

// The cheapest plane between bins by the SAH: the left part holds the references entering in
// bins < b, the right part those leaving in bins >= b (for object binning both are the bin's
// count); `extraLimit` bounds the references a plane may add (spatial splits' budget).
struct BinSweep {
  float cost = INFINITY;
  uint32_t split = 0;  // 0: no plane separates anything
  uint32_t leftCount = 0, rightCount = 0;
  Bounds3 left, right;
};

class SubtreeBuilder {
 public:
  // `limit` null: `budget` is this subtree's share of the spatial-split budget; else the subtree
  // is speculative, built with an unlimited budget before its share is known.
  SubtreeBuilder(const BuildContext& context, size_t budget, BudgetLimit limit, Subtree& out)
      : ctx_(context),
        budget_(limit.limit ? kUnlimitedBudget : budget),
        limit_(limit),
        out_(out) {
    const uint32_t bins = ctx_.options.binCount;
    objectBounds_.resize(size_t(3) * bins);
    objectCounts_.resize(size_t(3) * bins);
    spatialBounds_.resize(bins);
    entries_.resize(bins);
    exits_.resize(bins);
    planes_.resize(bins + 1);
    rightBounds_.resize(bins);
    rightCounts_.resize(bins);
  }

  Status build(std::vector<BuildPrim> prims, uint32_t depth) {
    out_.nodes.reserve(2 * prims.size());
    out_.refs.reserve(prims.size());
    out_.nodes.push_back({});
    return buildNode(0, std::move(prims), depth);
  }

 private:
  size_t splitsLeft() const { return budget_ - out_.used; }
  // The decisions so far hold for a starting budget of at least used + extra.
  void need(size_t extra) { out_.needed = std::max(out_.needed, saturatingAdd(out_.used, extra)); }

  BinSweep sweepBins(const Bounds3* bounds, const uint32_t* entering, const uint32_t* leaving,
                     uint32_t count, size_t extraLimit) {
    const uint32_t bins = ctx_.options.binCount;
    Bounds3 acc;
    uint32_t n = 0;
    for (uint32_t b = bins - 1; b > 0; --b) {
      acc.extend(bounds[b]);
      n += leaving[b];
      rightBounds_[b] = acc;
      rightCounts_[b] = n;
    }
    BinSweep best;
    acc = Bounds3{};
    n = 0;
    for (uint32_t b = 1; b < bins; ++b) {
      acc.extend(bounds[b - 1]);
      n += entering[b - 1];
      if (n == 0 || rightCounts_[b] == 0 || n + rightCounts_[b] - count > extraLimit) continue;
      const float cost =
          halfArea(acc) * float(n) + halfArea(rightBounds_[b]) * float(rightCounts_[b]);
      if (cost < best.cost) best = BinSweep{cost, b, n, rightCounts_[b], acc, rightBounds_[b]};
    }
    return best;
  }

  // The part of reference p between the planes lo and hi on `axis`, bounded conservatively by its
  // kind (core/primitives/) and cut to p's box; a kind that is never cut keeps its box cut to
  // the slab. `exact` for the references a split makes, not for the binning that only estimates
  // their cost.
  Bounds3 clip(const BuildPrim& p, int axis, float lo, float hi, bool exact) const {
    Bounds3 slab = p.bounds;
    slab.min[axis] = std::max(slab.min[axis], lo);
    slab.max[axis] = std::min(slab.max[axis], hi);
    if (slab.empty() || !p.splittable) return slab;
    const PrimitiveKindOps& kind = ctx_.kinds[p.ref >> gpu::PRIM_KIND_SHIFT];
    return intersectBounds(
        kind.clip(*ctx_.geometry, p.ref & gpu::PRIM_INDEX_MASK, axis, lo, hi, exact), slab);
  }

  Status makeLeaf(uint32_t nodeIndex, const Bounds3& bounds, const std::vector<BuildPrim>& prims) {
    const uint32_t first = uint32_t(out_.refs.size());
    for (const BuildPrim& p : prims) out_.refs.push_back(p.ref);
    out_.nodes[nodeIndex] = BvhNode{bounds.min, first, bounds.max, uint32_t(prims.size())};
    return {};
  }

  Status buildNode(uint32_t nodeIndex, std::vector<BuildPrim> prims, uint32_t depth) {
    if (out_.abandoned || limit_.exceeded(out_.needed)) {
      out_.abandoned = true;
      return {};
    }
    Bounds3 bounds, centroidBounds;
    for (const BuildPrim& p : prims) {
      bounds.extend(p.bounds);
      centroidBounds.extend(p.bounds.center());
    }
    out_.maxDepth = std::max(out_.maxDepth, depth);
    const uint32_t count = uint32_t(prims.size());
    if (count == 1) return makeLeaf(nodeIndex, bounds, prims);

    // Binned SAH on each axis (Wald 2007 bins only the widest; Embree, like pbrt, tries all
    // three and keeps the cheapest split), all three binned in one pass over the references.
    const glm::vec3 extent = centroidBounds.extent();
    const uint32_t bins = ctx_.options.binCount;
    glm::vec3 scale(0.0f);
    bool active[3];
    for (int axis = 0; axis < 3; ++axis) {
      active[axis] = extent[axis] > 0.0f;
      scale[axis] = float(bins) / extent[axis];
    }
    auto binOf = [&](const BuildPrim& p, int axis) {
      int b = int((p.bounds.center()[axis] - centroidBounds.min[axis]) * scale[axis]);
      return uint32_t(std::clamp(b, 0, int(bins) - 1));
    };
    std::fill(objectBounds_.begin(), objectBounds_.end(), Bounds3{});
    std::fill(objectCounts_.begin(), objectCounts_.end(), 0u);
    for (const BuildPrim& p : prims) {
      const glm::vec3 c = p.bounds.center();
      for (int axis = 0; axis < 3; ++axis) {
        if (!active[axis]) continue;
        const int b = std::clamp(int((c[axis] - centroidBounds.min[axis]) * scale[axis]), 0,
                                 int(bins) - 1);
        objectBounds_[axis * bins + b].extend(p.bounds);
        ++objectCounts_[axis * bins + b];
      }
    }
    float bestCost = INFINITY;
    int bestAxis = -1;
    BinSweep best;
    for (int axis = 0; axis < 3; ++axis) {
      if (!active[axis]) continue;
      const uint32_t* counts = &objectCounts_[axis * bins];
      const BinSweep sweep = sweepBins(&objectBounds_[axis * bins], counts, counts, count, 0);
      if (sweep.cost < bestCost) {
        bestCost = sweep.cost;
        bestAxis = axis;
        best = sweep;
      }
    }

    // Spatial splits (Stich, Friedrich & Dietrich 2009, "Spatial Splits in Bounding Volume
    // Hierarchies"): where the object split's children overlap, planes through the node's box
    // that cut references in two, each part with its own clipped box. Tried only while the
    // reference budget lasts and the overlap is a noticeable part of the scene (their alpha).
    int spatialAxis = -1;
    float spatialPlane = 0.0f;
    const Bounds3 overlap = intersectBounds(best.left, best.right);
    const bool overlapping = ctx_.spatialSplits && bestAxis >= 0 && !overlap.empty() &&
                             halfArea(overlap) > ctx_.options.spatialSplitOverlap * ctx_.rootArea;
    if (overlapping) need(1);
    if (overlapping && splitsLeft() > 0) {
      for (int axis = 0; axis < 3; ++axis) {
        const float lo = bounds.min[axis], width = (bounds.max[axis] - lo) / float(bins);
        if (!(width > 0.0f)) continue;
        auto binAt = [&](float x) {
          return uint32_t(std::clamp(int((x - lo) / width), 0, int(bins) - 1));
        };
        for (uint32_t b = 0; b <= bins; ++b) planes_[b] = lo + float(b) * width;
        std::fill(spatialBounds_.begin(), spatialBounds_.end(), Bounds3{});
        std::fill(entries_.begin(), entries_.end(), 0u);
        std::fill(exits_.begin(), exits_.end(), 0u);
        for (const BuildPrim& p : prims) {
          // An unsplittable reference goes whole to the side of its centroid.
          const bool whole = !p.splittable;
          const uint32_t b0 = binAt(whole ? p.bounds.center()[axis] : p.bounds.min[axis]);
          const uint32_t b1 = whole ? b0 : binAt(p.bounds.max[axis]);
          ++entries_[b0];
          ++exits_[b1];
          if (b0 == b1) {
            spatialBounds_[b0].extend(p.bounds);
          } else if ((p.ref >> gpu::PRIM_KIND_SHIFT) == gpu::PRIM_TRIANGLE) {
            binTriangleParts(ctx_.geometry->triangles[p.ref & gpu::PRIM_INDEX_MASK], p.bounds,
                             axis, b0, b1, planes_.data(), spatialBounds_.data(), crossings_);
          } else {
            for (uint32_t b = b0; b <= b1; ++b) {
              const float pl = b == b0 ? -INFINITY : planes_[b];
              const float ph = b == b1 ? INFINITY : planes_[b + 1];
              spatialBounds_[b].extend(clip(p, axis, pl, ph, false));
            }
          }
        }
        const BinSweep sweep =
            sweepBins(spatialBounds_.data(), entries_.data(), exits_.data(), count, splitsLeft());
        // A smaller budget makes the same choice as long as it allows this sweep's winner.
        if (sweep.split != 0) need(size_t(sweep.leftCount) + sweep.rightCount - count);
        if (sweep.cost < bestCost) {
          bestCost = sweep.cost;
          spatialAxis = axis;
          spatialPlane = planes_[sweep.split];
        }
      }
    }

    const float splitCost =
        ctx_.options.traversalCost + bestCost / std::max(halfArea(bounds), 1e-30f);
    const bool split =
        bestAxis >= 0 && (splitCost < float(count) || count > ctx_.options.maxLeafSize);
    if (!split && count <= ctx_.options.maxLeafSize) return makeLeaf(nodeIndex, bounds, prims);

    std::vector<BuildPrim> left, right;
    if (split && spatialAxis >= 0) {
      left.reserve(count);
      right.reserve(count);
      for (const BuildPrim& p : prims) {
        if (!p.splittable) {
          (p.bounds.center()[spatialAxis] < spatialPlane ? left : right).push_back(p);
        } else if (p.bounds.max[spatialAxis] <= spatialPlane) {
          left.push_back(p);
        } else if (p.bounds.min[spatialAxis] >= spatialPlane) {
          right.push_back(p);
        } else {
          const Bounds3 l = clip(p, spatialAxis, -INFINITY, spatialPlane, true);
          const Bounds3 r = clip(p, spatialAxis, spatialPlane, INFINITY, true);
          if (!l.empty()) left.push_back(BuildPrim{l, p.ref, p.splittable});
          if (!r.empty()) right.push_back(BuildPrim{r, p.ref, p.splittable});
        }
      }
      if (left.empty() || right.empty()) {
        left.clear();
        right.clear();
      } else {
        // Unsigned as in the budget's accounting: parts that clip to nothing wrap it around.
        const size_t extra = left.size() + right.size() - count;
        need(extra);
        out_.used += std::min(splitsLeft(), extra);
      }
    }
    if (left.empty() && split) {
      left.reserve(best.leftCount);
      right.reserve(best.rightCount);
      for (const BuildPrim& p : prims) {
        (binOf(p, bestAxis) < best.split ? left : right).push_back(p);
      }
    }
    if (left.empty() || right.empty()) {
      // All centroids coincide (or binning could not separate them): split by index so that
      // the recursion always makes progress.
      left.assign(prims.begin(), prims.begin() + count / 2);
      right.assign(prims.begin() + count / 2, prims.end());
    }
    prims = {};
    if (depth + 1 > ctx_.options.maxDepth) {
      return Error{"BVH: the tree needs more than " + std::to_string(ctx_.options.maxDepth) +
                   " levels (traversal stack size " + std::to_string(gpu::BVH_STACK_SIZE) +
                   "); the scene has too many primitives in one place"};
    }
    const uint32_t leftNode = uint32_t(out_.nodes.size());
    out_.nodes.push_back({});
    out_.nodes.push_back({});
    out_.nodes[nodeIndex] = BvhNode{bounds.min, leftNode, bounds.max, 0u};
    if (left.size() >= kParallelGrain && right.size() >= kParallelGrain &&
        ctx_.tokens.tryTake()) {
      return buildChildrenInParallel(leftNode, std::move(left), std::move(right), depth + 1);
    }
    CURTAIN_TRY(buildNode(leftNode, std::move(left), depth + 1));
    return buildNode(leftNode + 1, std::move(right), depth + 1);
  }

  // The left child on this thread with the budget it has in the serial build, the right child on
  // a new thread (holding the token the caller took), speculatively; the right child is kept where
  // the budget the left child leaves allows its decisions, else built again with that budget.
  Status buildChildrenInParallel(uint32_t leftNode, std::vector<BuildPrim> left,
                                 std::vector<BuildPrim> right, uint32_t depth) {
    const bool speculative = limit_.limit != nullptr;
    const size_t leftBudget = splitsLeft();
    // The right child's budget is at most what the left child is given; known once it is built.
    std::atomic<size_t> rightLimit(leftBudget);
    const BudgetLimit rightBound =
        speculative ? BudgetLimit{limit_.limit, saturatingAdd(limit_.offset, out_.used)}
                    : BudgetLimit{&rightLimit, 0};
    Subtree l, r;
    std::vector<BuildPrim> workerPrims = speculative ? std::move(right) : right;
    std::thread worker([this, &r, rightBound, prims = std::move(workerPrims), depth]() mutable {
      SubtreeBuilder b(ctx_, 0, rightBound, r);
      r.status = b.build(std::move(prims), depth);
      ctx_.tokens.give();
    });
    {
      const BudgetLimit leftBound =
          speculative ? BudgetLimit{limit_.limit, saturatingAdd(limit_.offset, out_.used)}
                      : BudgetLimit{};
      SubtreeBuilder b(ctx_, leftBudget, leftBound, l);
      l.status = b.build(std::move(left), depth);
    }
    const size_t rightBudget = leftBudget - std::min(leftBudget, l.used);
    if (!speculative) rightLimit.store(rightBudget, std::memory_order_relaxed);
    ctx_.tokens.give();  // this thread waits: another subtree may use it
    worker.join();
    ctx_.tokens.take();
    out_.maxDepth = std::max(out_.maxDepth, l.maxDepth);
    if (l.abandoned || (speculative && r.abandoned)) {
      out_.abandoned = true;
      return {};
    }
    if (!l.status.ok()) return l.status;
    if (!speculative && (r.abandoned || r.needed > rightBudget)) {
      r = Subtree{};
      SubtreeBuilder b(ctx_, rightBudget, BudgetLimit{}, r);
      r.status = b.build(std::move(right), depth);
    }
    right = {};
    out_.maxDepth = std::max(out_.maxDepth, r.maxDepth);
    need(l.needed);
    out_.used += l.used;
    need(r.needed);
    out_.used += r.used;
    if (!r.status.ok()) return r.status;
    append(l, leftNode);
    append(r, leftNode + 1);
    return {};
  }

  // Places subtree s with its root at nodes[slot] and its descendants and references after those
  // already built.
  void append(const Subtree& s, uint32_t slot) {
    const uint32_t nodeBase = uint32_t(out_.nodes.size()) - 1;  // s's node k >= 1 goes to base + k
    const uint32_t refBase = uint32_t(out_.refs.size());
    auto moved = [&](BvhNode n) {
      n.leftOrFirst += n.primCount > 0 ? refBase : nodeBase;
      return n;
    };
    out_.nodes[slot] = moved(s.nodes[0]);
    for (size_t k = 1; k < s.nodes.size(); ++k) out_.nodes.push_back(moved(s.nodes[k]));
    out_.refs.insert(out_.refs.end(), s.refs.begin(), s.refs.end());
  }

  const BuildContext& ctx_;
  const size_t budget_;  // references spatial splits may add in this subtree
  const BudgetLimit limit_;
  Subtree& out_;
  // Working space, reused by every node.
  std::vector<Bounds3> objectBounds_;  // [axis * bins + bin]
  std::vector<uint32_t> objectCounts_;
  std::vector<Bounds3> spatialBounds_;
  std::vector<uint32_t> entries_, exits_;
  std::vector<float> planes_;  // bins + 1 planes of the spatial bins
  std::vector<Bounds3> rightBounds_;
  std::vector<uint32_t> rightCounts_;
  std::vector<glm::vec3> crossings_;
};

}  // namespace

Status buildBvhNodes(const GpuGeometry* geometry, std::vector<BuildPrim> prims,
                     const BvhBuildOptions& options, Bvh& out) {
  if (prims.empty()) {
    // An empty scene: one empty leaf whose inverted box no ray can enter.
    out.nodes.assign(1, BvhNode{glm::vec3(1e30f), 0u, glm::vec3(-1e30f), 0u});
    return {};
  }
  Bounds3 root;
  for (const BuildPrim& p : prims) root.extend(p.bounds);
  const size_t budget =
      geometry ? size_t(double(options.spatialSplitBudget) * double(prims.size())) : 0;
  const unsigned threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  ThreadTokens tokens(int(threads) - 1);
  const BuildContext ctx{geometry,
                         options,
                         primitiveKinds(),
                         std::max(halfArea(root), 1e-30f),
                         budget > 0,
                         tokens};
  Subtree tree;
  SubtreeBuilder builder(ctx, budget, BudgetLimit{}, tree);
  tree.status = builder.build(std::move(prims), 0);
  out.stats.maxDepth = tree.maxDepth;
  CURTAIN_TRY(tree.status);
  out.nodes = std::move(tree.nodes);
  out.primRefs = std::move(tree.refs);
  return {};
}

}  // namespace curtain
