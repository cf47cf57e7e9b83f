// A material's "dispersion" in Curtain JSON (scenes/FORMAT.md, host/core/import/json_dispersion.h):
// each form, the constant ior it sets, and each malformed input's exact message.
#include <gtest/gtest.h>

#include "core/feature_set.h"
#include "core/import/json_scene.h"
#include "core/spectral/dispersion.h"

namespace curtain {
namespace {

Result<Scene> withDispersion(const std::string& dispersion, const std::string& extra = "") {
  const std::string text = R"({"materials": {"glass": {"kt": 1)" + extra + R"(, "dispersion": )" +
                           dispersion + R"(}}, "spheres": [{"center": [0, 0, 0], "radius": 1,
                           "material": "glass"}]})";
  return parseJsonScene(text, "scene.json", ".");
}

std::string errorOf(const Result<Scene>& r) { return r.ok() ? "(loaded)" : r.error().message; }

TEST(JsonDispersion, NamedGlassSetsSellmeierAndTheDLineIor) {
  Result<Scene> s = withDispersion(R"({"glass": "BK7"})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->dispersion.size(), 1u);
  EXPECT_EQ(s->dispersion[0].model, gpu::DISPERSION_SELLMEIER);
  EXPECT_NEAR(s->materials[0].ior, 1.5168f, 1e-4f);
  EXPECT_TRUE(analyzeScene(s.value(), 4).has(gpu::FEATURE_SPECTRAL));
}

TEST(JsonDispersion, SellmeierCauchyAndAbbeForms) {
  Result<Scene> s = withDispersion(R"({"sellmeier": {"B": [1.03961212, 0.231792344, 1.01046945],
                                       "C": [0.00600069867, 0.0200179144, 103.560653]}})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_NEAR(s->materials[0].ior, 1.5168f, 1e-4f);
  Result<Scene> c = withDispersion(R"({"cauchy": [1.5, 0.004]})");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->dispersion[0].model, gpu::DISPERSION_CAUCHY);
  EXPECT_NEAR(c->materials[0].ior, 1.5 + 0.004 / (0.58756 * 0.58756), 1e-6);
  Result<Scene> a = withDispersion(R"({"abbe": 40})", R"(, "ior": 1.6)");
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_NEAR(a->materials[0].ior, 1.6f, 1e-5f);
}

TEST(JsonDispersion, SceneWithoutDispersionStaysRgb) {
  Result<Scene> s = parseJsonScene(R"({"materials": {"glass": {"kt": 1, "ior": 1.5}},
      "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "glass"}]})",
                                   "scene.json", ".");
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->dispersion.empty());
  EXPECT_FALSE(analyzeScene(s.value(), 4).has(gpu::FEATURE_SPECTRAL));
}

TEST(JsonDispersion, MalformedInputsNameTheField) {
  EXPECT_EQ(errorOf(withDispersion(R"({"glass": "crown"})")),
            "scene.json: /materials/glass/dispersion/glass: unknown glass 'crown' (valid: BK7, "
            "SF11, fused-silica, diamond)");
  EXPECT_EQ(errorOf(withDispersion(R"({"glass": "BK7", "abbe": 30})")),
            "scene.json: /materials/glass/dispersion: expected an object with one of \"glass\", "
            "\"sellmeier\", \"cauchy\", \"abbe\", got {\"glass\":\"BK7\",\"abbe\":30}");
  EXPECT_EQ(errorOf(withDispersion(R"({"abbe": -3})")),
            "scene.json: /materials/glass/dispersion/abbe: expected a positive number, got -3");
  EXPECT_EQ(errorOf(withDispersion(R"({"cauchy": [1.5]})")),
            "scene.json: /materials/glass/dispersion/cauchy: expected an array of 2 or 3 numbers "
            "[A, B(, C)], got [1.5]");
  EXPECT_EQ(errorOf(withDispersion(R"({"sellmeier": {"B": [1, 0, 0], "C": [0.2, 0, 0]}})")),
            "scene.json: /materials/glass/dispersion: the index of refraction is not a finite "
            "number >= 1 at 360 nm");
  EXPECT_EQ(errorOf(withDispersion(R"({"sellmeier": {"B": [1, 0, 0], "C": [-1, 0, 0]}})")),
            "scene.json: /materials/glass/dispersion/sellmeier/C/0: expected a number >= 0 (um^2), "
            "got -1");
}

}  // namespace
}  // namespace curtain
