// KHR_materials_dispersion in glTF (docs/spectral.md, host/core/import/gltf_material.h): the
// Abbe number V_d = 20 / dispersion with the material's ior as n_d, only where it refracts.
#include <gtest/gtest.h>

#include "core/feature_set.h"
#include "core/import/gltf_importer.h"
#include "core/import/gltf_material.h"
#include "core/spectral/dispersion.h"
#include "import/import_test_files.h"

namespace curtain {
namespace {

using json = nlohmann::json;
using test::triangleGltf;
using test::writeGltf;

json dispersiveGltf(double dispersion, double thickness) {
  json g = triangleGltf();
  g["extensionsUsed"] = {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume",
                         "KHR_materials_dispersion"};
  g["materials"][0] = {{"name", "Flint"},
                       {"extensions",
                        {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}},
                         {"KHR_materials_ior", {{"ior", 1.6}}},
                         {"KHR_materials_volume", {{"thicknessFactor", thickness}}},
                         {"KHR_materials_dispersion", {{"dispersion", dispersion}}}}}};
  return g;
}

TEST(GltfDispersion, AbbeNumberFromTheExtension) {
  Result<Scene> s = loadGltf(writeGltf("d.gltf", dispersiveGltf(0.5, 1.0)));
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->dispersion.size(), 1u);
  const gpu::MaterialDispersion& d = s->dispersion[0];
  EXPECT_EQ(d.model, gpu::DISPERSION_CAUCHY);
  const double nd = spectral::dispersiveIor(d, 0.0, spectral::kLambdaDNm);
  const double vd = (nd - 1.0) / (spectral::dispersiveIor(d, 0.0, spectral::kLambdaFNm) -
                                  spectral::dispersiveIor(d, 0.0, spectral::kLambdaCNm));
  EXPECT_NEAR(nd, 1.6, 5e-6);   // measured 5e-7 (float coefficients), bound 5e-6
  EXPECT_NEAR(vd, 40.0, 1e-3);  // V_d = 20 / 0.5; measured 5e-5, bound 1e-3
  EXPECT_TRUE(analyzeScene(s.value(), 4).has(gpu::FEATURE_SPECTRAL));
}

TEST(GltfDispersion, ZeroOrThinWalledDoesNotDisperse) {
  for (auto [dispersion, thickness] : {std::pair{0.0, 1.0}, std::pair{0.5, 0.0}}) {
    Result<Scene> s = loadGltf(writeGltf("n.gltf", dispersiveGltf(dispersion, thickness)));
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_TRUE(s->dispersion.empty());
    EXPECT_FALSE(analyzeScene(s.value(), 4).has(gpu::FEATURE_SPECTRAL));
  }
}

}  // namespace
}  // namespace curtain
