// Issue 6: the SPD's own "Database Analysis" table (../shared/scenes/spd/README.md) reproduced.
// Under its stated conditions (512 x 512 with rays through the pixel corners, i.e. 513 x 513 eye
// rays; maximum tree depth 5 and no adaptive cut-off; a shadow ray only toward lights the surface
// faces; true curved primitives) the counts of eye-hit, reflected, refracted and shadow rays must be
// within 10% of the table ("should all be within about 10%" for any classical ray tracer).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/scene_loader.h"
#include "gpu_fixture.h"
#include "render/renderer.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

struct SpdRow {
  const char* file;
  uint64_t eyeHits, reflected, refracted, shadow;
};

// The table, copied from the SPD's Readme (teapot is compared against teapot-s12, whose prims
// count the table gives; see the README's notes).
const SpdRow kTable[] = {
    {"spd/balls-s4.nff", 263169, 175095, 0, 954368},
    {"spd/gears-s4.nff", 245086, 304643, 207564, 2246955},
    {"spd/mount-s6.nff", 173125, 354769, 354769, 412922},
    {"spd/rings-s7.nff", 263169, 315236, 0, 1085002},
    {"spd/teapot-s12.nff", 161120, 225248, 0, 407656},
    {"spd/tetra-s6.nff", 49788, 0, 0, 46112},
    {"spd/tree-s11.nff", 169836, 0, 0, 1097419},
};

bool within10(uint64_t got, uint64_t want) {
  if (want == 0) return got == 0;
  return std::abs(double(got) - double(want)) <= 0.10 * double(want);
}

class SpdStatistics : public GpuTest {};

// rings-s7 (4200 thin cylinders) was 19% (reflected) and 12% (shadow) above the table while the
// float cone test lost precision on thin, far cones (issues 6 and 7, shaders/lib/intersect.glsl).
TEST_F(SpdStatistics, RayCountsMatchTheDatabaseAnalysisTable) {
  std::printf("| database | eye hits (SPD) | reflected (SPD) | refracted (SPD) | shadow (SPD) |\n");
  for (const SpdRow& row : kTable) {
    std::filesystem::path path = sharedScene(row.file);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    RenderOptions o;
    o.width = 513;
    o.height = 513;
    o.cornerRays = true;
    o.maxDepth = 5;
    o.minContribution = 0.0f;
    auto r = Renderer::create(ctx(), s.value(), o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    r.value()->addSamples(1);
    const RayCounts& c = r.value()->rayCounts();
    std::printf("| %s | %llu (%llu) | %llu (%llu) | %llu (%llu) | %llu (%llu) |\n", row.file,
                (unsigned long long)c.cameraHits, (unsigned long long)row.eyeHits,
                (unsigned long long)c.reflected, (unsigned long long)row.reflected,
                (unsigned long long)c.refracted, (unsigned long long)row.refracted,
                (unsigned long long)c.shadow, (unsigned long long)row.shadow);
    EXPECT_EQ(c.camera, 513u * 513u);
    EXPECT_TRUE(within10(c.cameraHits, row.eyeHits)) << row.file << " eye hits";
    EXPECT_TRUE(within10(c.reflected, row.reflected)) << row.file << " reflected";
    EXPECT_TRUE(within10(c.refracted, row.refracted)) << row.file << " refracted";
    EXPECT_TRUE(within10(c.shadow, row.shadow)) << row.file << " shadow";
  }
}

}  // namespace
}  // namespace curtain::test
