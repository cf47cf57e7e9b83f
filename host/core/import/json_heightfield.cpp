#include "json_heightfield.h"

#include "../heightfield/heightfield_files.h"
#include "../heightfield/heightfield_generators.h"

namespace curtain {

namespace {

Result<HeightfieldGenerator> parseGenerator(const JsonNode& node) {
  CURTAIN_TRY(checkKeys(node, {"type", "resolution", "seed", "octaves", "frequency", "lacunarity",
                               "gain", "value", "corners"}));
  HeightfieldGenerator g;
  CURTAIN_TRY(requireKey(node, "type"));
  Result<std::string> type = readChoice(node.child("type"), {"fbm", "sine", "flat", "single-cell"});
  if (!type) return type.error();
  g.type = type.value();
  if (node.has("resolution")) {
    JsonNode r = node.child("resolution");
    if (!r.value.is_array() || r.value.size() != 2) {
      return r.error("expected [width, height] in samples, got " + describeJson(r.value));
    }
    Result<uint32_t> w = readInteger(r.element(0), 2, kMaxHeightfieldSide);
    if (!w) return w.error();
    Result<uint32_t> h = readInteger(r.element(1), 2, kMaxHeightfieldSide);
    if (!h) return h.error();
    g.width = w.value();
    g.height = h.value();
  }
  auto integer = [](uint32_t lo, uint32_t hi) {
    return [lo, hi](const JsonNode& n) { return readInteger(n, lo, hi); };
  };
  CURTAIN_TRY(readOptionalKey(node, "seed", g.seed, integer(0, 0xFFFFFFFFu)));
  CURTAIN_TRY(readOptionalKey(node, "octaves", g.octaves, integer(1, 16)));
  CURTAIN_TRY(readOptionalKey(node, "frequency", g.frequency, readPositive));
  CURTAIN_TRY(readOptionalKey(node, "lacunarity", g.lacunarity, readPositive));
  CURTAIN_TRY(readOptionalKey(node, "gain", g.gain, readPositive));
  CURTAIN_TRY(readOptionalKey(node, "value", g.value, readNumber));
  if (node.has("corners")) {
    Result<std::vector<float>> c = readNumbers(node.child("corners"), 4);
    if (!c) return c.error();
    for (int i = 0; i < 4; ++i) g.corners[i] = c.value()[i];
  }
  return g;
}

}  // namespace

Status appendJsonHeightfield(Scene& scene, const JsonNode& node, const std::filesystem::path& baseDir,
                             const JsonMaterialLookup& material) {
  CURTAIN_TRY(checkKeys(node, {"file", "generator", "origin", "extent", "heightScale", "material",
                               "quadtree"}));
  if (node.has("file") == node.has("generator")) {
    return node.error("give exactly one of \"file\" and \"generator\"");
  }
  HeightSamples samples;
  if (node.has("file")) {
    JsonNode fileNode = node.child("file");
    Result<std::string> file = readString(fileNode);
    if (!file) return file.error();
    std::filesystem::path path(file.value());
    if (path.is_relative()) path = baseDir / path;
    Result<HeightSamples> loaded = loadHeightMap(path);
    if (!loaded) return fileNode.error(loaded.error().message);
    samples = std::move(loaded.value());
  } else {
    JsonNode genNode = node.child("generator");
    Result<HeightfieldGenerator> g = parseGenerator(genNode);
    if (!g) return g.error();
    Result<HeightSamples> made = generateHeightfield(g.value());
    if (!made) return genNode.error(made.error().message);
    samples = std::move(made.value());
  }
  HeightfieldDesc h;
  h.width = samples.width;
  h.height = samples.height;
  h.heights = std::move(samples.heights);
  CURTAIN_TRY(readOptionalKey(node, "origin", h.origin, readVec3));
  CURTAIN_TRY(requireKey(node, "extent"));
  {
    JsonNode e = node.child("extent");
    Result<std::vector<float>> v = readNumbers(e, 2);
    if (!v) return v.error();
    if (!(v.value()[0] > 0.0f && v.value()[1] > 0.0f)) {
      return e.error("expected two positive sizes [x, z], got " + describeJson(e.value));
    }
    h.extent = glm::vec2(v.value()[0], v.value()[1]);
  }
  CURTAIN_TRY(readOptionalKey(node, "heightScale", h.heightScale, readNumber));
  CURTAIN_TRY(readOptionalKey(node, "quadtree", h.minMaxQuadtree, readBool));
  Result<uint32_t> m = material(node);
  if (!m) return m.error();
  h.material = m.value();
  CURTAIN_TRY(validateHeightfield(h, scene.materials.size(),
                                  node.file + (node.pointer.empty() ? "" : ": " + node.pointer)));
  scene.heightfields.push_back(std::move(h));
  return {};
}

}  // namespace curtain
