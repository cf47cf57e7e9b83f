// NFF importer: each keyword on small inline files with exact expected values, every SPD scene
// against the counts in ../shared/scenes/spd/README.md, malformed input with exact messages, and
// load time of the largest files.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "core/import/nff_importer.h"
#include "support/test_support.h"

namespace curtain {
namespace {

// Writes `text` to a file in this test's output folder and returns its path.
std::filesystem::path writeNff(const std::string& name, const std::string& text) {
  std::filesystem::path path = test::outputDir("nff_importer") / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

Scene loadOk(const std::string& name, const std::string& text) {
  Result<Scene> r = loadNff(writeNff(name, text));
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : Scene{};
}

// The message of a load that must fail, with the file's path replaced by "F".
std::string loadError(const std::string& name, const std::string& text) {
  std::filesystem::path path = writeNff(name, text);
  Result<Scene> r = loadNff(path);
  if (r.ok()) return "(loaded)";
  std::string message = r.error().message;
  const std::string prefix = path.string();
  if (message.compare(0, prefix.size(), prefix) == 0) message = "F" + message.substr(prefix.size());
  return message;
}

const std::string kView =
    "v\nfrom 1 2 3\nat 0 0 0.5\nup 0 0 1\nangle 45\nhither 0.01\nresolution 320 240\n";

float triangleArea(const Mesh& m, size_t t) {
  glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
            c = m.positions[m.indices[3 * t + 2]];
  return 0.5f * glm::length(glm::cross(b - a, c - a));
}

glm::vec3 triangleNormal(const Mesh& m, size_t t) {
  glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
            c = m.positions[m.indices[3 * t + 2]];
  return glm::cross(b - a, c - a);
}

TEST(NffImporter, ViewSetsCameraAndResolution) {
  Scene s = loadOk("view.nff", kView);
  EXPECT_TRUE(s.hasCamera);
  EXPECT_EQ(s.camera.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.camera.target, glm::vec3(0, 0, 0.5f));
  EXPECT_EQ(s.camera.up, glm::vec3(0, 0, 1));
  EXPECT_EQ(s.settings.width, 320u);
  EXPECT_EQ(s.settings.height, 240u);
  // The angle spans the centres of the outer pixel rows: half-height tan(22.5 deg) * 240 / 239.
  double expected = 2.0 * std::atan(std::tan(22.5 * M_PI / 180.0) * 240.0 / 239.0);
  EXPECT_NEAR(s.camera.verticalFovRadians, expected, 1e-6);
  EXPECT_FLOAT_EQ(s.camera.focusDistance, glm::length(glm::vec3(1, 2, 2.5f)));
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.background, glm::vec3(0.0f));  // no 'b': black
}

TEST(NffImporter, ViewEntriesInAnyOrder) {
  Scene s = loadOk("view_order.nff",
                   "v\nresolution 8 8\nangle 90\nhither 0\nup 0 1 0\nat 0 0 -1\nfrom 0 0 0\n");
  EXPECT_EQ(s.camera.position, glm::vec3(0.0f));
  EXPECT_EQ(s.settings.width, 8u);
  EXPECT_NEAR(s.camera.verticalFovRadians, 2.0 * std::atan(8.0 / 7.0), 1e-6);
}

TEST(NffImporter, VerticalFovHelper) {
  EXPECT_NEAR(nffVerticalFovRadians(45.0f, 512), 2.0 * std::atan(std::tan(M_PI / 8) * 512 / 511), 1e-7);
}

TEST(NffImporter, Background) {
  Scene s = loadOk("b.nff", "b 0.078 0.361 0.753\n");
  EXPECT_EQ(s.background, glm::vec3(0.078f, 0.361f, 0.753f));
}

TEST(NffImporter, LightsShareSqrtNOver2N) {
  // Readme.txt: each of N lights, and the ambient term, gets sqrt(N) / (2N).
  Scene s = loadOk("l.nff", "l 1 2 3\nl -1 -2 -3 0.5 0.25 1\n");
  ASSERT_EQ(s.lights.size(), 2u);
  const float share = std::sqrt(2.0f) / 4.0f;
  EXPECT_EQ(s.lights[0].type, gpu::LIGHT_POINT);
  EXPECT_EQ(s.lights[0].flags, 0u);  // NFF lights do not fall off
  EXPECT_EQ(s.lights[0].position, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.lights[0].intensity, glm::vec3(share));
  EXPECT_EQ(s.lights[1].position, glm::vec3(-1, -2, -3));
  EXPECT_EQ(s.lights[1].intensity, glm::vec3(0.5f, 0.25f, 1.0f) * share);
  EXPECT_EQ(s.ambient, glm::vec3(share));
}

TEST(NffImporter, FillMaterialIsClassicWhitted) {
  Scene s = loadOk("f.nff", "f 1 0.5 0.25 0.8 0.3 20 0.6 1.5\ns 0 0 0 1\n");
  ASSERT_EQ(s.materials.size(), 1u);
  ASSERT_EQ(s.materialNames.size(), 1u);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.diffuse, glm::vec3(0.8f, 0.4f, 0.2f));  // Kd * rgb
  EXPECT_EQ(m.specular, glm::vec3(0.3f));             // Ks, uncoloured highlight
  EXPECT_EQ(m.reflection, glm::vec3(0.3f));           // Ks is the mirror-ray weight
  EXPECT_EQ(m.phongExponent, 20.0f);
  EXPECT_EQ(m.transmission, glm::vec3(0.6f));
  EXPECT_EQ(m.ior, 1.5f);
  EXPECT_EQ(m.flags, 0u);
  EXPECT_EQ(m.emission, glm::vec3(0.0f));
  EXPECT_EQ(m.absorption, glm::vec3(0.0f));
}

TEST(NffImporter, OpaqueMaterialIgnoresIor) {
  Scene s = loadOk("f_opaque.nff", "f 1 1 1 1 0 100000 0 0\ns 0 0 0 1\n");
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].ior, 1.0f);
  EXPECT_EQ(s.materials[0].phongExponent, 100000.0f);
}

TEST(NffImporter, IdenticalFillLinesShareAMaterial) {
  Scene s = loadOk("f_dedup.nff",
                   "f 1 0 0 1 0 1 0 1\ns 0 0 0 1\nf 0 1 0 1 0 1 0 1\ns 1 0 0 1\n"
                   "f 1 0 0 1 0 1 0 1\ns 2 0 0 1\n");
  ASSERT_EQ(s.materials.size(), 2u);
  ASSERT_EQ(s.spheres.size(), 3u);
  EXPECT_EQ(s.spheres[0].material, 0u);
  EXPECT_EQ(s.spheres[1].material, 1u);
  EXPECT_EQ(s.spheres[2].material, 0u);
}

TEST(NffImporter, ObjectsBeforeAnyFillGetWhiteDiffuse) {
  Scene s = loadOk("nofill.nff", "s 0 0 0 1\n");
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].diffuse, glm::vec3(1.0f));
  EXPECT_EQ(s.materials[0].reflection, glm::vec3(0.0f));
  EXPECT_EQ(s.materials[0].flags, 0u);
}

TEST(NffImporter, Sphere) {
  Scene s = loadOk("s.nff", "f 1 1 1 1 0 1 0 1\ns 1 -2 3.5 0.25\n");
  ASSERT_EQ(s.spheres.size(), 1u);
  EXPECT_EQ(s.spheres[0].center, glm::vec3(1, -2, 3.5f));
  EXPECT_EQ(s.spheres[0].radius, 0.25f);
  EXPECT_EQ(s.spheres[0].material, 0u);
  EXPECT_TRUE(s.warnings.empty());
}

TEST(NffImporter, NegativeSphereRadiusWarns) {
  Scene s = loadOk("s_inside.nff", "s 0 0 0 -2\ns 0 0 0 -3\n");
  ASSERT_EQ(s.spheres.size(), 2u);
  EXPECT_EQ(s.spheres[0].radius, 2.0f);
  EXPECT_EQ(s.warnings.size(), 1u);  // once, not per sphere
}

TEST(NffImporter, ConeOnOneLineAndOnThree) {
  Scene s = loadOk("c.nff", "c 0 0 0 0.15 0 0 1 0.1005\nc\n1 2 3 0.5\n4 5 6 0.5\n");
  ASSERT_EQ(s.cones.size(), 2u);
  EXPECT_EQ(s.cones[0].base, glm::vec3(0.0f));
  EXPECT_EQ(s.cones[0].baseRadius, 0.15f);
  EXPECT_EQ(s.cones[0].apex, glm::vec3(0, 0, 1));
  EXPECT_EQ(s.cones[0].apexRadius, 0.1005f);
  EXPECT_EQ(s.cones[1].base, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.cones[1].apex, glm::vec3(4, 5, 6));
  EXPECT_EQ(s.cones[1].baseRadius, s.cones[1].apexRadius);  // a cylinder
}

TEST(NffImporter, PolygonKeepsWinding) {
  Scene s = loadOk("p.nff", "p 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n");
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_EQ(s.instances[0].mesh, 0u);
  EXPECT_EQ(s.instances[0].objectToWorld, glm::mat4(1.0f));
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_TRUE(m.normals.empty());
  ASSERT_EQ(m.indices.size(), 6u);
  for (size_t t = 0; t < 2; ++t) {
    EXPECT_GT(triangleNormal(m, t).z, 0.0f);  // front: (v1 - v0) x (v2 - v0) = +z
    EXPECT_FLOAT_EQ(triangleArea(m, t), 0.5f);
  }
}

// True when (x, y) lies strictly inside the triangle's projection on the xy plane.
bool coversXy(const Mesh& m, size_t t, float x, float y) {
  float sides[3];
  for (int i = 0; i < 3; ++i) {
    glm::vec3 a = m.positions[m.indices[3 * t + i]], b = m.positions[m.indices[3 * t + (i + 1) % 3]];
    sides[i] = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
  }
  return (sides[0] > 0 && sides[1] > 0 && sides[2] > 0) || (sides[0] < 0 && sides[1] < 0 && sides[2] < 0);
}

TEST(NffImporter, ConcavePolygonIsEarClipped) {
  // An L shape (area 3, notch at x > 1, y > 1) wound clockwise seen from +z (front -z), starting
  // at a convex corner that cannot see the whole polygon: a fan from vertex 0 would cover part of
  // the notch, e.g. (1.5, 1.1), and sum to area 4.
  Scene s = loadOk("p_concave.nff", "p 6\n0 2 0\n1 2 0\n1 1 0\n2 1 0\n2 0 0\n0 0 0\n");
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.indices.size(), 12u);  // 6 - 2 triangles
  float area = 0.0f;
  for (size_t t = 0; t < 4; ++t) {
    EXPECT_LT(triangleNormal(m, t).z, 0.0f);
    EXPECT_FALSE(coversXy(m, t, 1.5f, 1.1f)) << "triangle " << t << " covers the notch";
    area += triangleArea(m, t);
  }
  EXPECT_FLOAT_EQ(area, 3.0f);
}

TEST(NffImporter, PolygonPatchHasNormals) {
  Scene s = loadOk("pp.nff", "pp 3\n0 0 0 0 0 1\n1 0 0 0 0.6 0.8\n0 1 0 0.6 0 0.8\n");
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.normals.size(), 3u);
  EXPECT_EQ(m.normals[1], glm::vec3(0, 0.6f, 0.8f));
  EXPECT_EQ(m.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(NffImporter, ConsecutivePolygonsShareAMesh) {
  const std::string tri = "p 3\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string patch = "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n";
  Scene s = loadOk("grouping.nff", "f 1 0 0 1 0 1 0 1\n" + tri + tri + "s 5 5 5 1\n" + tri +
                                       "f 0 1 0 1 0 1 0 1\n" + tri + patch + patch +
                                       "f 1 0 0 1 0 1 0 1\n" + tri);
  // Runs: 3 red p (a sphere does not break a run), 1 green p, 2 green pp, 1 red p.
  ASSERT_EQ(s.meshes.size(), 4u);
  ASSERT_EQ(s.instances.size(), 4u);
  EXPECT_EQ(s.meshes[0].indices.size(), 9u);
  EXPECT_EQ(s.meshes[0].material, 0u);
  EXPECT_EQ(s.meshes[1].material, 1u);
  EXPECT_TRUE(s.meshes[1].normals.empty());
  EXPECT_EQ(s.meshes[2].indices.size(), 6u);
  EXPECT_EQ(s.meshes[2].normals.size(), 6u);
  EXPECT_EQ(s.meshes[3].material, 0u);
  EXPECT_EQ(triangleCount(s), 7u);
}

TEST(NffImporter, CommentsAndSigns) {
  Scene s = loadOk("comments.nff", "# a comment line\ns +1 2e0 -3 1 # trailing comment\n#\n"
                                   "s 1.5e+1 0 0 2#touching\n");
  ASSERT_EQ(s.spheres.size(), 2u);
  EXPECT_EQ(s.spheres[0].center, glm::vec3(1, 2, -3));
  EXPECT_EQ(s.spheres[1].center, glm::vec3(15, 0, 0));
  EXPECT_EQ(s.spheres[1].radius, 2.0f);
}

TEST(NffImporter, CrlfLineEnds) {
  Scene s = loadOk("crlf.nff", "l 1 2 3\r\nl 4 5 6 1 1 1\r\ns 0 0 0 1\r\n");
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.spheres.size(), 1u);
}

TEST(NffImporter, NoViewFramesTheBounds) {
  Scene s = loadOk("noview.nff", "s 0 0 0 1\n");
  Scene framed = s;
  frameSceneBounds(framed);
  EXPECT_TRUE(s.hasCamera);
  EXPECT_EQ(s.camera.position, framed.camera.position);
  EXPECT_EQ(s.camera.target, glm::vec3(0.0f));
  EXPECT_EQ(s.settings.width, RenderSettings{}.width);
}

TEST(NffImporter, SourceIsThePath) {
  std::filesystem::path path = writeNff("source.nff", "s 0 0 0 1\n");
  Result<Scene> r = loadNff(path);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->source, path.string());
}

// ---- Malformed input: exact messages ("F" is the file's path) ---------------------------------

TEST(NffImporterErrors, UnknownKeyword) {
  EXPECT_EQ(loadError("e_kw.nff", "s 0 0 0 1\n\nx 1 2\n"), "F:3: unknown keyword 'x'");
}

TEST(NffImporterErrors, TooFewNumbers) {
  EXPECT_EQ(loadError("e_from.nff", "v\nfrom 1 2\nat 0 0 0\n"), "F:2: expected 3 numbers after 'from'");
  EXPECT_EQ(loadError("e_s.nff", "s 1 2 3\n"), "F:1: expected 4 numbers after 's'");
  EXPECT_EQ(loadError("e_f.nff", "f 1 1 1 1 0 1 0\n"), "F:1: expected 8 numbers after 'f'");
  EXPECT_EQ(loadError("e_c.nff", "\nc 0 0 0 1 0 0 1\n"), "F:2: expected 8 numbers after 'c'");
  EXPECT_EQ(loadError("e_b.nff", "b 1 x 1\n"), "F:1: expected 3 numbers after 'b'");
}

TEST(NffImporterErrors, MalformedNumbers) {
  EXPECT_EQ(loadError("e_num.nff", "s 1 2.0.1 3 1\n"), "F:1: expected 4 numbers after 's'");
  EXPECT_EQ(loadError("e_nan.nff", "s 0 0\nnan 1\n"), "F:2: 'nan' is not a finite number");
  EXPECT_EQ(loadError("e_inf.nff", "b inf 0 0\n"), "F:1: 'inf' is not a finite number");
  EXPECT_EQ(loadError("e_big.nff", "s 1e39 0 0 1\n"), "F:1: '1e39' is not a finite number");
  EXPECT_EQ(loadError("e_huge.nff", "s 1e999 0 0 1\n"), "F:1: '1e999' is not a finite number");
}

TEST(NffImporterErrors, Light) {
  EXPECT_EQ(loadError("e_l4.nff", "l 1 2 3 4\n"), "F:1: expected 3 or 6 numbers after 'l'");
  EXPECT_EQ(loadError("e_l7.nff", "l 1 2 3 4 5 6 7\n"), "F:1: expected 3 or 6 numbers after 'l'");
  EXPECT_EQ(loadError("e_l2.nff", "l 1 2\n3\n"), "F:1: expected 3 or 6 numbers after 'l'");
  EXPECT_EQ(loadError("e_lnan.nff", "l 1 2 nan\n"), "F:1: 'nan' is not a finite number");
}

TEST(NffImporterErrors, View) {
  EXPECT_EQ(loadError("e_v.nff", "v\nfrom 0 0 1\nat 0 0 0\nup 0 1 0\nangle 45\nresolution 8 8\nl 1 1 1\n"),
            "F:7: expected from, at, up, angle, hither and resolution once each in the 'v' block, "
            "got 'l'");
  EXPECT_EQ(loadError("e_vdup.nff", "v\nfrom 0 0 1\nfrom 0 0 1\n"),
            "F:3: expected from, at, up, angle, hither and resolution once each in the 'v' block, "
            "got 'from'");
  const std::string head = "v\nfrom 0 0 1\nat 0 0 0\nup 0 1 0\n";
  EXPECT_EQ(loadError("e_angle.nff", head + "angle 180\nhither 1\nresolution 8 8\n"),
            "F:5: angle must be between 0 and 180 degrees");
  EXPECT_EQ(loadError("e_hither.nff", head + "angle 45\nhither -1\nresolution 8 8\n"),
            "F:6: hither must not be negative");
  EXPECT_EQ(loadError("e_res.nff", head + "angle 45\nhither 1\nresolution 8 0.5\n"),
            "F:7: expected 2 integers from 2 to 16384 after 'resolution'");
  EXPECT_EQ(loadError("e_eye.nff", "v\nfrom 0 0 0\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 8 8\n"),
            "F:1: 'from' and 'at' are the same point");
  EXPECT_EQ(loadError("e_up.nff", "v\nfrom 0 0 1\nat 0 0 0\nup 0 0 2\nangle 45\nhither 1\nresolution 8 8\n"),
            "F:1: 'up' is zero or parallel to the view direction");
}

TEST(NffImporterErrors, Polygons) {
  EXPECT_EQ(loadError("e_p2.nff", "p 2\n0 0 0\n1 0 0\n"), "F:1: 'p' needs at least 3 vertices, got 2");
  EXPECT_EQ(loadError("e_pn.nff", "p x\n"), "F:1: expected a vertex count after 'p'");
  EXPECT_EQ(loadError("e_pshort.nff", "\np 4\n0 0 0\n1 0 0\n1 1 0\n"),
            "F:2: expected 4 vertices of 3 numbers after 'p 4'");
  EXPECT_EQ(loadError("e_ppshort.nff", "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0\n"),
            "F:1: expected 3 vertices of 6 numbers after 'pp 3'");
}

TEST(NffImporterErrors, Shapes) {
  EXPECT_EQ(loadError("e_r0.nff", "s 0 0 0 0\n"), "F:1: sphere radius must not be zero");
  EXPECT_EQ(loadError("e_cone.nff", "c 1 1 1 1 1 1 1 0.5\n"), "F:1: cone base and apex are the same point");
  EXPECT_EQ(loadError("e_csign.nff", "c 0 0 0 1 0 0 1 -1\n"), "F:1: cone radii must have the same sign");
  EXPECT_EQ(loadError("e_czero.nff", "c 0 0 0 0 0 0 1 0\n"), "F:1: cone radii must not both be zero");
  EXPECT_EQ(loadError("e_ior.nff", "f 1 1 1 1 0 1 0.5 0\n"), "F:1: index of refraction must be positive when T > 0");
}

TEST(NffImporterErrors, MissingFile) {
  Result<Scene> r = loadNff("/nonexistent/scene.nff");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "/nonexistent/scene.nff: file not found");
}

// ---- Every SPD scene ----------------------------------------------------------------------------

struct SpdCounts {
  const char* file;
  size_t spheres, cones;
  size_t triangles;  // README's p/pp columns: an N-vertex polygon is N - 2 triangles
  size_t lights;
  size_t materials;  // distinct `f` lines
};

// From the "Files" table of ../shared/scenes/spd/README.md (s, c, p and pp by vertex count, l);
// distinct materials counted on the files (the table counts `f` lines).
const SpdCounts kSpd[] = {
    {"balls-s1.nff", 10, 0, 2, 3, 2},          {"balls-s2.nff", 91, 0, 2, 3, 2},
    {"balls-s3.nff", 820, 0, 2, 3, 2},         {"balls-s4.nff", 7381, 0, 2, 3, 2},
    {"gears-s1.nff", 0, 0, 574, 5, 2},         {"gears-s2.nff", 0, 0, 4578, 5, 8},
    {"gears-s4.nff", 0, 0, 36610, 5, 63},      {"mount-s1.nff", 4, 0, 8, 1, 2},
    {"mount-s3.nff", 4, 0, 128, 1, 2},         {"mount-s6.nff", 4, 0, 8192, 1, 2},
    {"rings-s1.nff", 30, 30, 2, 3, 7},         {"rings-s2.nff", 150, 150, 2, 3, 7},
    {"rings-s7.nff", 4200, 4200, 2, 3, 7},     {"teapot-s1.nff", 0, 0, 58, 2, 3},
    {"teapot-s2.nff", 0, 0, 248, 2, 3},        {"teapot-s6.nff", 0, 0, 2328, 2, 3},
    {"teapot-s12.nff", 0, 0, 9408, 2, 3},      {"tetra-s1.nff", 0, 0, 4, 1, 1},
    {"tetra-s3.nff", 0, 0, 64, 1, 1},          {"tetra-s6.nff", 0, 0, 4096, 1, 1},
    {"tetra-s7.nff", 0, 0, 16384, 1, 1},       {"tree-s1.nff", 3, 3, 2, 7, 2},
    {"tree-s4.nff", 31, 31, 2, 7, 2},          {"tree-s11.nff", 4095, 4095, 2, 7, 2},
    {"tree-s12.nff", 8191, 8191, 2, 7, 2},     {"jacks-s1.nff", 6, 3, 0, 1, 1},
    {"jacks-s3.nff", 438, 219, 0, 1, 1},       {"jacks-s4.nff", 3510, 1755, 0, 1, 1},
    {"lattice-s2.nff", 27, 54, 0, 6, 4},       {"lattice-s12.nff", 2197, 6084, 0, 6, 4},
    {"shells-s1.nff", 361, 0, 0, 1, 1},        {"shells-s5.nff", 5761, 0, 0, 1, 1},
    {"sombrero-s1.nff", 0, 0, 1922, 1, 1},     {"nurbtst.nff", 0, 0, 1500, 1, 1},
    {"sample.nff", 0, 1, 880, 1, 4},           {"balls-s1-t.nff", 0, 0, 1082, 3, 2},
    {"rings-s1-t.nff", 0, 0, 3962, 3, 7},      {"tree-s4-t.nff", 0, 0, 4094, 7, 2},
    {"mount-s6-t.nff", 0, 0, 8624, 1, 2},
};

class SpdScene : public testing::TestWithParam<SpdCounts> {};

TEST_P(SpdScene, LoadsWithTheReadmeCounts) {
  const SpdCounts& want = GetParam();
  std::filesystem::path path = test::sharedScene(std::string("spd/") + want.file);
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> r = loadNff(path);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Scene& s = r.value();
  EXPECT_EQ(s.spheres.size(), want.spheres);
  EXPECT_EQ(s.cones.size(), want.cones);
  EXPECT_EQ(triangleCount(s), want.triangles);
  EXPECT_EQ(s.lights.size(), want.lights);
  EXPECT_EQ(s.materials.size(), want.materials);
  EXPECT_EQ(s.materialNames.size(), s.materials.size());
  EXPECT_TRUE(s.hasCamera);
  EXPECT_TRUE(s.warnings.empty());
  for (const Mesh& m : s.meshes) {
    EXPECT_TRUE(m.normals.empty() || m.normals.size() == m.positions.size());
    for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
  }
}

INSTANTIATE_TEST_SUITE_P(AllFiles, SpdScene, testing::ValuesIn(kSpd),
                         [](const testing::TestParamInfo<SpdCounts>& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.size() - 4);
                           for (char& c : name) if (c == '-') c = '_';
                           return name;
                         });

TEST(SpdScenes, EveryFileInTheFolderIsListed) {
  std::filesystem::path dir = test::sharedScene("spd");
  CURTAIN_REQUIRE_SHARED_SCENE(dir);
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.path().extension() == ".nff";
  EXPECT_EQ(files, std::size(kSpd));
}

TEST(SpdScenes, BallsCameraLightsAndMaterials) {
  std::filesystem::path path = test::sharedScene("spd/balls-s3.nff");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> r = loadNff(path);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Scene& s = r.value();
  // README: 2.1 1.3 1.7 / 0 0 0 / 0 0 1 / 45 / 0.01 / 512x512, b 0.078 0.361 0.753.
  EXPECT_EQ(s.camera.position, glm::vec3(2.1f, 1.3f, 1.7f));
  EXPECT_EQ(s.camera.target, glm::vec3(0.0f));
  EXPECT_EQ(s.camera.up, glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(s.camera.verticalFovRadians, nffVerticalFovRadians(45.0f, 512));
  EXPECT_EQ(s.settings.width, 512u);
  EXPECT_EQ(s.settings.height, 512u);
  EXPECT_EQ(s.background, glm::vec3(0.078f, 0.361f, 0.753f));
  EXPECT_FLOAT_EQ(s.ambient.x, std::sqrt(3.0f) / 6.0f);
  for (const Light& l : s.lights) EXPECT_EQ(l.flags, 0u);
  for (const Material& m : s.materials) EXPECT_EQ(m.flags, 0u);
}

TEST(SpdScenes, MountGlassSpheres) {
  std::filesystem::path path = test::sharedScene("spd/mount-s6.nff");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> r = loadNff(path);
  ASSERT_TRUE(r.ok()) << r.error().message;
  // NFF-FORMAT.md: 1 1 1 Kd 0.1 Ks 0.1 Shine 101.148 T 0.9 ior 1.5.
  const Material& glass = r->materials[r->spheres[0].material];
  EXPECT_EQ(glass.diffuse, glm::vec3(0.1f));
  EXPECT_EQ(glass.reflection, glm::vec3(0.1f));
  EXPECT_EQ(glass.phongExponent, 101.148f);
  EXPECT_EQ(glass.transmission, glm::vec3(0.9f));
  EXPECT_EQ(glass.ior, 1.5f);
}

TEST(SpdScenes, GearFacesTriangulateInsideThePolygon) {
  // The 144-vertex concave faces must triangulate to exactly their own area: compare the summed
  // triangle area of each gear face with the polygon's shoelace area, on gears-s1.
  std::filesystem::path path = test::sharedScene("spd/gears-s1.nff");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  std::ifstream in(path);
  std::vector<double> faceAreas;
  for (std::string line; std::getline(in, line);) {
    if (line != "p 144") continue;
    std::vector<glm::dvec3> pts(144);
    for (auto& p : pts) in >> p.x >> p.y >> p.z;
    double a = 0.0;  // faces are horizontal (z constant): the xy shoelace is the area
    for (size_t i = 0; i < pts.size(); ++i) {
      const glm::dvec3& p = pts[i];
      const glm::dvec3& q = pts[(i + 1) % pts.size()];
      a += p.x * q.y - q.x * p.y;
    }
    faceAreas.push_back(0.5 * std::fabs(a));
  }
  ASSERT_EQ(faceAreas.size(), 2u);
  Result<Scene> r = loadNff(path);
  ASSERT_TRUE(r.ok()) << r.error().message;
  double total = 0.0, horizontal = 0.0;
  for (const Mesh& m : r->meshes) {
    for (size_t t = 0; t < m.indices.size() / 3; ++t) {
      glm::vec3 n = triangleNormal(m, t);
      if (std::fabs(n.z) > 0.999f * glm::length(n) && m.positions[m.indices[3 * t]].z > 0.5f) {
        horizontal += triangleArea(m, t);  // gear faces (the floor is at z <= 0)
      }
      total += triangleArea(m, t);
    }
  }
  EXPECT_NEAR(horizontal, faceAreas[0] + faceAreas[1], 1e-4 * horizontal);
  EXPECT_GT(total, horizontal);
}

TEST(SpdScenes, LargestFilesLoadQuickly) {
  for (const char* file : {"gears-s4.nff", "teapot-s12.nff", "tetra-s7.nff", "tree-s12.nff"}) {
    std::filesystem::path path = test::sharedScene(std::string("spd/") + file);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    auto start = std::chrono::steady_clock::now();
    Result<Scene> r = loadNff(path);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(r.ok()) << r.error().message;
    std::printf("%s: %.1f ms (%zu triangles)\n", file, 1e3 * seconds, triangleCount(r.value()));
#ifdef NDEBUG
    EXPECT_LT(seconds, 0.5) << file;  // optimised builds; debug builds only report
#endif
  }
}

}  // namespace
}  // namespace curtain
