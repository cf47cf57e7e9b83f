// Watertightness (issue 8): rays aimed exactly at the shared edges and vertices of meshes through
// the renderer's own BVH traversal and triangle test (shaders/trace_rays.comp, host/render/ray_batch_tracer.h).
//
// Criterion "never miss", 0 misses of 1M+ rays:
// - closed meshes built in code (an icosphere of 1280 triangles, a cube of 12 whose edges are
//   axis-aligned), rays from an interior point toward edge points (the float nearest a point of a
//   shared edge) and vertices: every ray leaving an interior point must cross the surface;
// - the Stanford bunny (69k triangles, open at its base), rays from outside toward points of
//   edges shared by two triangles that face the same way along the ray (not a silhouette), and
//   toward interior vertices whose whole fan faces that way: their projections tile a
//   neighbourhood of the target, so the ray must hit something; a miss counts as a crack unless
//   the double-precision oracle misses the same float ray too (its target, rounded to float, fell
//   just outside where the edge ends in a vertex whose fan does not all face the ray).
// Woop et al.'s test decides a shared edge with the same edge function from both triangles, so a
// ray can fall on either side but not between; a miss would be a crack.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>

#include "core/gpu_geometry.h"
#include "core/scene_loader.h"
#include "gpu/gpu_fixture.h"
#include "render/ray_batch_tracer.h"
#include "oracle/analytic_scenes.h"
#include "oracle/oracle.h"
#include "stability_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

struct EdgeKey {
  uint64_t a, b;
  bool operator<(const EdgeKey& o) const { return a != o.a ? a < o.a : b < o.b; }
};
uint64_t vertexKey(glm::vec3 p) {
  // Positions identified bit for bit (meshes may repeat a position under several indices).
  uint64_t x = std::bit_cast<uint32_t>(p.x), y = std::bit_cast<uint32_t>(p.y),
           z = std::bit_cast<uint32_t>(p.z);
  return (x * 0x9E3779B97F4A7C15ull) ^ (y * 0xC2B2AE3D27D4EB4Full) ^ (z * 0x165667B19E3779F9ull);
}

struct Topology {
  std::map<EdgeKey, std::vector<uint32_t>> edgeTriangles;
  std::map<uint64_t, std::vector<uint32_t>> vertexTriangles;
  std::map<uint64_t, glm::vec3> vertexPosition;
  std::map<uint64_t, bool> vertexInterior;  // every incident edge shared by exactly two triangles
};

Topology buildTopology(const std::vector<gpu::Triangle>& tris) {
  Topology t;
  for (uint32_t i = 0; i < tris.size(); ++i) {
    if (isDegenerate(tris[i])) continue;
    glm::vec3 v[3] = {tris[i].v0, tris[i].v1, tris[i].v2};
    for (int k = 0; k < 3; ++k) {
      uint64_t a = vertexKey(v[k]), b = vertexKey(v[(k + 1) % 3]);
      t.edgeTriangles[{std::min(a, b), std::max(a, b)}].push_back(i);
      t.vertexTriangles[a].push_back(i);
      t.vertexPosition[a] = v[k];
      t.vertexInterior.emplace(a, true);
    }
  }
  for (const auto& [e, list] : t.edgeTriangles) {
    if (list.size() != 2) t.vertexInterior[e.a] = t.vertexInterior[e.b] = false;
  }
  return t;
}

glm::dvec3 faceNormal(const gpu::Triangle& t) {
  return glm::cross(glm::dvec3(t.v1) - glm::dvec3(t.v0), glm::dvec3(t.v2) - glm::dvec3(t.v0));
}

struct Batch {
  std::vector<gpu::TestRay> rays;
  size_t edgeRays = 0, vertexRays = 0;
};

// Closed mesh: rays from `inside` toward every kind of target.
Batch closedMeshRays(const std::vector<gpu::Triangle>& tris, glm::vec3 inside, size_t count,
                     uint64_t seed) {
  Topology topo = buildTopology(tris);
  std::vector<std::pair<uint64_t, uint64_t>> edges;
  for (const auto& [e, list] : topo.edgeTriangles) edges.push_back({e.a, e.b});
  std::vector<uint64_t> verts;
  for (const auto& [k, p] : topo.vertexPosition) verts.push_back(k);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Batch b;
  for (size_t i = 0; i < count; ++i) {
    glm::vec3 target;
    if (i % 4 == 0) {
      target = topo.vertexPosition[verts[rng() % verts.size()]];
      ++b.vertexRays;
    } else {
      auto [ka, kb] = edges[rng() % edges.size()];
      glm::dvec3 pa(topo.vertexPosition[ka]), pb(topo.vertexPosition[kb]);
      target = glm::vec3(pa + u01(rng) * (pb - pa));
      ++b.edgeRays;
    }
    glm::vec3 d = glm::normalize(target - inside);
    b.rays.push_back({inside, 0.0f, d, INFINITY});
  }
  return b;
}

// Open mesh: rays from outside toward non-silhouette edges and fully facing interior vertices.
Batch openMeshRays(const std::vector<gpu::Triangle>& tris, size_t count, uint64_t seed) {
  Topology topo = buildTopology(tris);
  Bounds3 bounds;
  for (const auto& t : tris) {
    bounds.extend(t.v0);
    bounds.extend(t.v1);
    bounds.extend(t.v2);
  }
  double reach = 2.0 * glm::length(bounds.extent());
  std::vector<std::pair<EdgeKey, std::vector<uint32_t>>> shared;
  for (const auto& [e, list] : topo.edgeTriangles) {
    if (list.size() == 2) shared.push_back({e, list});
  }
  std::vector<uint64_t> interior;
  for (const auto& [k, in] : topo.vertexInterior) {
    if (in) interior.push_back(k);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto randomDir = [&]() {
    double z = 2 * u01(rng) - 1, phi = 2 * M_PI * u01(rng), r = std::sqrt(1 - z * z);
    return glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  Batch b;
  while (b.rays.size() < count) {
    glm::dvec3 d = randomDir();
    glm::vec3 target;
    bool ok = true;
    if (b.rays.size() % 4 == 0) {
      uint64_t k = interior[rng() % interior.size()];
      target = topo.vertexPosition[k];
      const auto& fan = topo.vertexTriangles[k];
      double s0 = glm::dot(faceNormal(tris[fan[0]]), d);
      for (uint32_t t : fan) ok = ok && glm::dot(faceNormal(tris[t]), d) * s0 > 0.0;
      if (ok) ++b.vertexRays;
    } else {
      const auto& [e, list] = shared[rng() % shared.size()];
      ok = glm::dot(faceNormal(tris[list[0]]), d) * glm::dot(faceNormal(tris[list[1]]), d) > 0.0;
      glm::dvec3 pa(topo.vertexPosition[e.a]), pb(topo.vertexPosition[e.b]);
      target = glm::vec3(pa + u01(rng) * (pb - pa));
      if (ok) ++b.edgeRays;
    }
    if (!ok) continue;
    glm::vec3 origin = glm::vec3(glm::dvec3(target) - reach * d);
    b.rays.push_back({origin, 0.0f, glm::normalize(target - origin), INFINITY});
  }
  return b;
}

class StabilityWatertight : public GpuTest {};

TEST_F(StabilityWatertight, WatertightMeshesNeverLeak) {
  struct Case {
    std::string name;
    Scene scene;
    bool closed;
    glm::vec3 inside;
    size_t rays;
  };
  std::vector<Case> cases;
  {
    Scene s;
    uint32_t m = oracle::addMaterial(s, makeDiffuseMaterial(glm::vec3(0.5f), true), "grey");
    addIcosphere(s, glm::vec3(0.3f, -0.2f, 0.1f), 1.0f, 3, m);
    cases.push_back({"icosphere (1280 triangles)", s, true, glm::vec3(0.3f, -0.2f, 0.1f), 300000});
  }
  {
    Scene s;
    uint32_t m = oracle::addMaterial(s, makeDiffuseMaterial(glm::vec3(0.5f), true), "grey");
    addCube(s, glm::vec3(0.0f), 1.0f, m);
    cases.push_back({"cube (12 triangles, centre)", s, true, glm::vec3(0.0f), 150000});
    cases.push_back({"cube (12 triangles, off-centre)", s, true, glm::vec3(0.3f, 0.1f, -0.6f), 150000});
  }
  std::filesystem::path bunny = sharedScene("meshes/stanford-bunny/stanford-bunny.obj");
  CURTAIN_REQUIRE_SHARED_SCENE(bunny);
  {
    Result<Scene> s = loadScene(bunny);
    ASSERT_TRUE(s.ok()) << s.error().message;
    cases.push_back({"Stanford bunny (69k triangles, open)", s.value(), false, glm::vec3(0.0f), 450000});
  }
  size_t total = 0, totalMisses = 0;
  std::string figures;
  for (const Case& c : cases) {
    GpuGeometry g = flattenGeometry(c.scene);
    Batch b = c.closed ? closedMeshRays(g.triangles, c.inside, c.rays, total + 1)
                       : openMeshRays(g.triangles, c.rays, total + 1);
    auto tracer = RayBatchTracer::create(ctx(), c.scene);
    ASSERT_TRUE(tracer.ok()) << tracer.error().message;
    std::vector<gpu::TestHit> hits = tracer.value()->closestHits(b.rays);
    ASSERT_EQ(hits.size(), b.rays.size());
    // A miss of a closed mesh from inside is a crack. On the open bunny the float ray (its target
    // rounded to float) can pass just outside the surface where the edge ends at a vertex whose
    // fan is not all facing the ray; the double-precision oracle decides: a GPU miss where the
    // oracle hits the same float ray is a crack, one where it misses too is not.
    size_t misses = 0, outside = 0;
    oracle::Oracle oracleScene(c.scene);
    for (size_t i = 0; i < hits.size(); ++i) {
      if (hits[i].primRef != gpu::INVALID_INDEX) continue;
      const gpu::TestRay& r = b.rays[i];
      oracle::Hit o = oracleScene.closestHit({glm::dvec3(r.origin), glm::dvec3(r.direction)}, 0.0,
                                             INFINITY);
      if (!c.closed && !o.hit) {
        ++outside;
        continue;
      }
      ++misses;
      ADD_FAILURE() << c.name << ": ray " << i << " missed; oracle "
                    << (o.hit ? "hits" : "misses") << " t " << o.t << " prim " << o.primRef;
    }
    total += b.rays.size();
    totalMisses += misses;
    char buf[240];
    std::snprintf(buf, sizeof buf, "%s: %zu rays (%zu at edges, %zu at vertices), %zu misses "
                  "(cracks)%s; ", c.name.c_str(), b.rays.size(), b.edgeRays, b.vertexRays, misses,
                  c.closed ? "" : (", " + std::to_string(outside) +
                                   " rays that the oracle misses too (float ray outside)").c_str());
    figures += buf;
    EXPECT_EQ(misses, 0u) << c.name;
  }
  figures += std::to_string(total) + " rays in all, " + std::to_string(totalMisses) + " misses";
  EXPECT_GE(total, 1000000u);
  reportCase("watertightness", "rays aimed exactly at shared edges and vertices never miss (0 misses)",
             figures, totalMisses == 0 && !HasFailure());
}

}  // namespace
}  // namespace curtain::test
