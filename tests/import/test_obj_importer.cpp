// OBJ/MTL importer: the MTL mapping (every illum model, dissolve, Ke) on small inline files, the
// eight Cornell boxes (values checked against their .mtl files and README counts), and the bunny.
#include <gtest/gtest.h>

#include <fstream>

#include "core/import/obj_importer.h"
#include "core/scene_loader.h"
#include "support/test_support.h"

namespace curtain {
namespace {

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  std::filesystem::path path = test::outputDir("obj_importer") / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// A unit square in the z = 0 plane facing +z, with material `mtl` from `lib`.
std::string square(const std::string& lib, const std::string& mtl) {
  return "mtllib " + lib + "\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl " + mtl + "\nf 1 2 3 4\n";
}

Scene loadOk(const std::filesystem::path& path) {
  Result<Scene> r = loadObj(path);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : Scene{};
}

// The material of a one-square file whose MTL holds `body` under "newmtl m".
Material materialFor(const std::string& name, const std::string& body) {
  writeFile(name + ".mtl", "newmtl m\n" + body);
  Scene s = loadOk(writeFile(name + ".obj", square(name + ".mtl", "m")));
  EXPECT_EQ(s.materials.size(), 1u);
  return s.materials.empty() ? Material{} : s.materials[0];
}

const std::string kBase = "Kd 0.5 0.25 0.125\nKs 0.3 0.2 0.1\nNs 40\nNi 1.6\n";

TEST(ObjImporter, Illum0And1AreDiffuseOnly) {
  for (int illum : {0, 1}) {
    Material m = materialFor("illum" + std::to_string(illum), kBase + "illum " + std::to_string(illum) + "\n");
    EXPECT_EQ(m.diffuse, glm::vec3(0.5f, 0.25f, 0.125f));
    EXPECT_EQ(m.specular, glm::vec3(0.0f));
    EXPECT_EQ(m.reflection, glm::vec3(0.0f));
    EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED);
  }
}

TEST(ObjImporter, Illum2And10HaveHighlights) {
  for (int illum : {2, 10}) {
    Material m = materialFor("illum" + std::to_string(illum), kBase + "illum " + std::to_string(illum) + "\n");
    EXPECT_EQ(m.specular, glm::vec3(0.3f, 0.2f, 0.1f));
    EXPECT_EQ(m.phongExponent, 40.0f);
    EXPECT_EQ(m.reflection, glm::vec3(0.0f));
    EXPECT_EQ(m.transmission, glm::vec3(0.0f));
    EXPECT_EQ(m.ior, 1.6f);
    EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED);
  }
}

TEST(ObjImporter, Illum3And8AreConstantMirrors) {
  for (int illum : {3, 8}) {
    Material m = materialFor("illum" + std::to_string(illum), kBase + "illum " + std::to_string(illum) + "\n");
    EXPECT_EQ(m.reflection, glm::vec3(0.3f, 0.2f, 0.1f));
    EXPECT_EQ(m.transmission, glm::vec3(0.0f));
    EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED);
  }
}

TEST(ObjImporter, Illum5IsAFresnelMirror) {
  Material m = materialFor("illum5", kBase + "illum 5\n");
  EXPECT_EQ(m.reflection, glm::vec3(0.3f, 0.2f, 0.1f));
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_SCHLICK_CONDUCTOR);
}

TEST(ObjImporter, GlassModelsRefractWithFresnel) {
  for (int illum : {4, 7, 9}) {
    Material m = materialFor("illum" + std::to_string(illum),
                             kBase + "Tf 0.9 0.8 0.7\nillum " + std::to_string(illum) + "\n");
    EXPECT_EQ(m.reflection, glm::vec3(0.3f, 0.2f, 0.1f));
    EXPECT_EQ(m.transmission, glm::vec3(0.9f, 0.8f, 0.7f));
    EXPECT_EQ(m.ior, 1.6f);
    EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_FRESNEL_DIELECTRIC);
  }
}

TEST(ObjImporter, Illum6RefractsWithoutFresnel) {
  Material m = materialFor("illum6", kBase + "Tf 0.9 0.8 0.7\nillum 6\n");
  EXPECT_EQ(m.transmission, glm::vec3(0.9f, 0.8f, 0.7f));
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED);
}

TEST(ObjImporter, GlassTransmissionFallsBackToDissolveThenOne) {
  EXPECT_EQ(materialFor("glass_d", kBase + "d 0.25\nillum 7\n").transmission, glm::vec3(0.75f));
  EXPECT_EQ(materialFor("glass_clear", kBase + "illum 7\n").transmission, glm::vec3(1.0f));
}

TEST(ObjImporter, DissolveIsThinWalledTransmission) {
  Material d = materialFor("dissolve", kBase + "d 0.25\nillum 2\n");
  EXPECT_EQ(d.transmission, glm::vec3(0.75f));
  EXPECT_EQ(d.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_THIN_WALLED);
  Material tr = materialFor("transparency", kBase + "Tr 0.4\nillum 2\n");  // Tr = 1 - d
  EXPECT_NEAR(tr.transmission.x, 0.4f, 1e-6f);
  EXPECT_EQ(tr.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_THIN_WALLED);
}

TEST(ObjImporter, MissingIorIsOne) {
  EXPECT_EQ(materialFor("noior", "Kd 1 1 1\nillum 2\n").ior, 1.0f);
}

TEST(ObjImporter, UnknownIllumWarnsAndReadsAs2) {
  writeFile("illum12.mtl", "newmtl m\n" + kBase + "illum 12\n");
  Scene s = loadOk(writeFile("illum12.obj", square("illum12.mtl", "m")));
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].specular, glm::vec3(0.3f, 0.2f, 0.1f));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("illum 12"), std::string::npos) << s.warnings[0];
}

// A 2 x 1 emitter at y = 1 facing down (its winding) over a floor at y = 0.
std::filesystem::path writeEmitterFiles() {
  writeFile("emitter.mtl", "newmtl glow\nKd 0.5 0.5 0.5\nKe 2 4 8\nillum 2\n"
                           "newmtl floor\nKd 1 1 1\nillum 2\n");
  return writeFile("emitter.obj",
                   "mtllib emitter.mtl\nv 0 1 0\nv 2 1 0\nv 2 1 1\nv 0 1 1\n"
                   "v -1 0 -1\nv 3 0 -1\nv 3 0 2\nv -1 0 2\n"
                   "usemtl glow\nf 1 2 3 4\nusemtl floor\nf 5 8 7 6\n");
}

TEST(ObjImporter, EmissiveMeshKeepsItsEmissionAndAddsNoLight) {
  // Emitters light the scene as area lights made by loadScene, so the importer adds no stand-in.
  Scene s = loadOk(writeEmitterFiles());
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.materials[0].emission, glm::vec3(2, 4, 8));
  EXPECT_TRUE(s.lights.empty());
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
}

TEST(ObjImporter, LoadSceneMakesEmissiveTrianglesAreaLights) {
  Result<Scene> r = loadScene(writeEmitterFiles());
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Scene& s = r.value();
  ASSERT_EQ(s.lights.size(), 2u);  // the quad's two triangles; the floor does not emit
  float area = 0.0f;
  for (const Light& l : s.lights) {
    EXPECT_EQ(l.type, gpu::LIGHT_TRIANGLE);
    EXPECT_EQ(l.intensity, glm::vec3(2, 4, 8));  // radiance Ke, not a power
    EXPECT_NEAR(l.direction.y, -1.0f, 1e-6f);     // emits down, toward the floor
    EXPECT_NEAR(l.position.y, 1.0f, 1e-6f);
    area += 0.5f * glm::length(glm::cross(l.edgeU, l.edgeV));
  }
  EXPECT_FLOAT_EQ(area, 2.0f);
  EXPECT_TRUE(s.warnings.empty());
}

TEST(ObjImporter, NormalsUvsAndDeduplication) {
  Scene s = loadOk(writeFile("normals.obj",
                             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 0.25\n"
                             "f 1/1/1 2/2/1 3/3/1 4/4/1\n"));
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.positions.size(), 4u);  // the fan's shared corners are one vertex each
  ASSERT_EQ(m.normals.size(), 4u);
  EXPECT_EQ(m.normals[2], glm::vec3(0, 0, 1));
  ASSERT_EQ(m.uvs.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    if (m.positions[i] == glm::vec3(0, 1, 0)) {
      EXPECT_EQ(m.uvs[i], glm::vec2(0.0f, 0.75f));  // v flipped to glTF's convention
    }
  }
  // tinyobjloader splits a quad along a diagonal of its choice; winding and area are kept.
  ASSERT_EQ(m.indices.size(), 6u);
  float area = 0.0f;
  for (size_t t = 0; t < 2; ++t) {
    glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
              c = m.positions[m.indices[3 * t + 2]];
    glm::vec3 n = glm::cross(b - a, c - a);
    EXPECT_GT(n.z, 0.0f);
    area += 0.5f * glm::length(n);
  }
  EXPECT_FLOAT_EQ(area, 1.0f);
  // No mtllib: one default normalised diffuse material.
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materialNames[0], "obj default");
  EXPECT_EQ(s.materials[0].flags, gpu::MATERIAL_NORMALIZED);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_TRUE(s.hasCamera);
}

TEST(ObjImporter, PartialNormalsAreDroppedWithAWarning) {
  Scene s = loadOk(writeFile("partial.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                                            "f 1//1 2//1 3//1\nf 2 4 3\n"));
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_TRUE(s.meshes[0].normals.empty());
  EXPECT_EQ(s.warnings.size(), 1u);
}

TEST(ObjImporter, MissingFile) {
  Result<Scene> r = loadObj("/nonexistent/box.obj");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "/nonexistent/box.obj: file not found");
}

TEST(ObjImporter, MissingMaterialLibraryWarns) {
  Scene s = loadOk(writeFile("nomtl.obj", square("absent.mtl", "m")));
  EXPECT_FALSE(s.warnings.empty());
  EXPECT_EQ(triangleCount(s), 2u);
}

// ---- Shared scenes ------------------------------------------------------------------------------

struct CornellCounts {
  const char* file;
  size_t triangles;  // README: faces after fan triangulation
  size_t lights;     // triangles of the ceiling lamp (one quad each), made lights by loadScene
};

const CornellCounts kCornell[] = {
    {"CornellBox-Original.obj", 36, 2},     {"CornellBox-Mirror.obj", 36, 2},
    {"CornellBox-Sphere.obj", 2188, 2},     {"CornellBox-Water.obj", 7088, 2},
    {"CornellBox-Glossy.obj", 1112, 2},     {"CornellBox-Empty-RG.obj", 12, 2},
    {"CornellBox-Empty-CO.obj", 12, 2},     {"CornellBox-Empty-White.obj", 12, 2},
    {"CornellBox-Empty-Squashed.obj", 12, 2},
};

Scene loadSceneOk(const std::filesystem::path& path) {
  Result<Scene> r = loadScene(path);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : Scene{};
}

class CornellBox : public testing::TestWithParam<CornellCounts> {};

TEST_P(CornellBox, LoadsLitAndFramed) {
  std::filesystem::path path = test::sharedScene(std::string("cornell-box/") + GetParam().file);
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  EXPECT_TRUE(loadOk(path).lights.empty());  // the importer alone adds none
  Scene s = loadSceneOk(path);
  EXPECT_EQ(triangleCount(s), GetParam().triangles);
  ASSERT_EQ(s.lights.size(), GetParam().lights);
  // The lamp's triangles are at the ceiling and emit down, into the box.
  Bounds3 b = sceneBounds(s);
  for (const Light& l : s.lights) {
    EXPECT_EQ(l.type, gpu::LIGHT_TRIANGLE);
    for (glm::vec3 p : {l.position, l.position + l.edgeU, l.position + l.edgeV}) {
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, b.min)) && glm::all(glm::lessThanEqual(p, b.max)));
      EXPECT_GT(p.y, b.max.y - 0.05f);
    }
    EXPECT_LT(l.direction.y, -0.99f);
  }
  // Camera in front of the open side (+z), looking toward -z, red wall on the left.
  EXPECT_TRUE(s.hasCamera);
  EXPECT_GT(s.camera.position.z, b.max.z);
  glm::vec3 forward = glm::normalize(s.camera.target - s.camera.position);
  EXPECT_LT(forward.z, -0.99f);
  EXPECT_GT(glm::cross(forward, s.camera.up).x, 0.99f);  // image right is +x
  EXPECT_EQ(s.materialNames.size(), s.materials.size());
}

INSTANTIATE_TEST_SUITE_P(AllVariants, CornellBox, testing::ValuesIn(kCornell),
                         [](const testing::TestParamInfo<CornellCounts>& info) {
                           std::string name = info.param.file;
                           name = name.substr(11, name.size() - 15);  // drop "CornellBox-", ".obj"
                           for (char& c : name) if (c == '-') c = '_';
                           return name;
                         });

const Material& named(const Scene& s, const std::string& name) {
  for (size_t i = 0; i < s.materials.size(); ++i) {
    if (s.materialNames[i] == name) return s.materials[i];
  }
  ADD_FAILURE() << "no material " << name;
  static Material none{};
  return none;
}

TEST(CornellBoxes, OriginalMaterialsAndLight) {
  std::filesystem::path path = test::sharedScene("cornell-box/CornellBox-Original.obj");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene s = loadOk(path);
  // CornellBox-Original.mtl
  const Material& light = named(s, "light");
  EXPECT_EQ(light.emission, glm::vec3(17, 12, 4));
  EXPECT_EQ(light.diffuse, glm::vec3(0.78f));
  const Material& left = named(s, "leftWall");
  EXPECT_EQ(left.diffuse, glm::vec3(0.63f, 0.065f, 0.05f));
  EXPECT_EQ(left.specular, glm::vec3(0.0f));
  EXPECT_EQ(left.phongExponent, 10.0f);
  EXPECT_EQ(left.ior, 1.5f);
  EXPECT_EQ(left.flags, gpu::MATERIAL_NORMALIZED);
  EXPECT_EQ(named(s, "rightWall").diffuse, glm::vec3(0.14f, 0.45f, 0.091f));
  // The light quad: x -0.24..0.23, z -0.22..0.16 at y = 1.98, facing down; through loadScene
  // its two triangles are area lights of radiance Ke.
  Scene lit = loadSceneOk(path);
  ASSERT_EQ(lit.lights.size(), 2u);
  float area = 0.0f;
  for (const Light& l : lit.lights) {
    EXPECT_EQ(l.type, gpu::LIGHT_TRIANGLE);
    EXPECT_EQ(l.intensity, glm::vec3(17, 12, 4));
    EXPECT_NEAR(l.position.y, 1.98f, 1e-6f);
    EXPECT_NEAR(l.direction.y, -1.0f, 1e-6f);
    area += 0.5f * glm::length(glm::cross(l.edgeU, l.edgeV));
  }
  EXPECT_NEAR(area, 0.47f * 0.38f, 1e-5f);
}

TEST(CornellBoxes, MirrorAndGlass) {
  std::filesystem::path mirrorPath = test::sharedScene("cornell-box/CornellBox-Mirror.obj");
  std::filesystem::path spherePath = test::sharedScene("cornell-box/CornellBox-Sphere.obj");
  CURTAIN_REQUIRE_SHARED_SCENE(mirrorPath);
  CURTAIN_REQUIRE_SHARED_SCENE(spherePath);
  const Material tall = named(loadOk(mirrorPath), "tallBox");  // Ks 0.95, Ns 1000, illum 5
  EXPECT_EQ(tall.reflection, glm::vec3(0.95f));
  EXPECT_EQ(tall.phongExponent, 1000.0f);
  EXPECT_EQ(tall.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_SCHLICK_CONDUCTOR);
  Scene s = loadOk(spherePath);
  const Material& glass = named(s, "rightSphere");  // Ks 0.3, Tf 0.1, Ni 2.5, illum 7
  EXPECT_EQ(glass.reflection, glm::vec3(0.3f));
  EXPECT_EQ(glass.transmission, glm::vec3(0.1f));
  EXPECT_EQ(glass.ior, 2.5f);
  EXPECT_EQ(glass.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_FRESNEL_DIELECTRIC);
  // The tessellated spheres carry vn normals.
  bool sphereNormals = false;
  for (const Mesh& m : s.meshes) {
    if (s.materialNames[m.material] == "rightSphere") sphereNormals = m.normals.size() == m.positions.size();
  }
  EXPECT_TRUE(sphereNormals);
}

TEST(SharedMeshes, StanfordBunny) {
  std::filesystem::path path = test::sharedScene("meshes/stanford-bunny/stanford-bunny.obj");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene s = loadOk(path);
  EXPECT_EQ(triangleCount(s), 69451u);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].positions.size(), 35947u - 1113u);  // README: 1,113 vertices unused
  EXPECT_TRUE(s.meshes[0].normals.empty());
  EXPECT_TRUE(s.lights.empty());
}

}  // namespace
}  // namespace curtain
