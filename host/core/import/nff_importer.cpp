#include "nff_importer.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <vector>

// SPD "Database Analysis" (Readme.txt, copied in ../shared/scenes/spd/README.md): its eye, reflect,
// refract and shadow ray counts, "within about 10%" for any classic ray tracer, assume
//  - 512 x 512 with one eye ray through each pixel corner: 513 x 513 = 263169 eye rays (the four
//    corner values averaged per pixel, no subdivision); "background" is the share that miss;
//  - maximum tree depth 5, the eye ray being depth 1, and no adaptive cut-off (Curtain's
//    minContribution must be 0 and maxDepth 5 to compare; the importer keeps the defaults);
//  - a reflection ray at every hit on a reflective (Ks > 0) or transmitting surface and a
//    refraction ray (Snell) at every hit on a transmitter, the reflection ray still cast on total
//    internal reflection. The SPD's Readme says every transmitter is also reflective; the
//    gears' transmitters have Ks = 0, so such a transmitter reflects its Fresnel share (below);
//  - one shadow ray per light, only when the surface normal faces the light (even on transmitters);
//  - spheres, cylinders and cones as true curved primitives, not tessellated; opaque objects
//    one-sided, the teapot double-sided; patches smooth-shaded;
//  - the seven databases at their default size, except teapot, whose row is teapot-s12.nff.

namespace curtain {
namespace {

// A whitespace tokenizer over the whole file: tokens are views into the text, '#' starts a
// comment, and line numbers are counted as newlines are crossed (no iostream per token: gears-s4
// has 1.3 MB of numbers).
class Lexer {
 public:
  explicit Lexer(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}

  // The next token, crossing lines; empty at the end of the text.
  std::string_view next() {
    skip(true);
    tokenLine_ = line_;
    const char* start = p_;
    while (p_ < end_ && !isSpace(*p_) && *p_ != '\n' && *p_ != '#') ++p_;
    return std::string_view(start, static_cast<size_t>(p_ - start));
  }

  // True when nothing but spaces and a comment is left on the current line.
  bool lineEnded() {
    skip(false);
    return p_ == end_ || *p_ == '\n';
  }

  int tokenLine() const { return tokenLine_; }

  // Bytes not yet read: an upper bound on what the rest of the file can still hold.
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

  void skip(bool crossLines) {
    while (p_ < end_) {
      char c = *p_;
      if (isSpace(c)) {
        ++p_;
      } else if (c == '#') {
        while (p_ < end_ && *p_ != '\n') ++p_;
      } else if (c == '\n' && crossLines) {
        ++p_;
        ++line_;
      } else {
        return;
      }
    }
  }

  const char* p_;
  const char* end_;
  int line_ = 1;
  int tokenLine_ = 1;
};

enum class NumberStatus { Ok, NotANumber, NotFinite };

NumberStatus parseFloat(std::string_view token, float& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);  // from_chars refuses '+'
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || ptr != token.data() + token.size()) return NumberStatus::NotANumber;
  // Out of double range, or finite in double but not in float: both are non-finite for us.
  if (ec == std::errc::result_out_of_range) return NumberStatus::NotFinite;
  out = static_cast<float>(value);
  return std::isfinite(out) ? NumberStatus::Ok : NumberStatus::NotFinite;
}

bool parseCount(std::string_view token, uint32_t& out) {
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
  return !token.empty() && ec == std::errc() && ptr == token.data() + token.size();
}

// Ear clipping on the polygon's plane (Meisters 1975), because SPD gear faces are concave; the
// first corner's winding is kept, so every triangle faces where the polygon does. Appends local
// vertex indices; collinear vertices are dropped (their ears have no area).
void triangulate(const std::vector<glm::vec3>& pts, std::vector<uint32_t>& out,
                 std::vector<uint32_t>& ring) {
  const size_t n = pts.size();
  if (n == 3) {
    out.insert(out.end(), {0u, 1u, 2u});
    return;
  }
  // Newell's normal: robust for any simple polygon, its dominant axis picks the projection.
  glm::dvec3 normal(0.0);
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 a(pts[i]), b(pts[(i + 1) % n]);
    normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  glm::dvec3 absN = glm::abs(normal);
  int axis = absN.x > absN.y ? (absN.x > absN.z ? 0 : 2) : (absN.y > absN.z ? 1 : 2);
  auto fan = [&](const std::vector<uint32_t>& idx) {
    for (size_t i = 1; i + 1 < idx.size(); ++i) out.insert(out.end(), {idx[0], idx[i], idx[i + 1]});
  };
  ring.resize(n);
  for (uint32_t i = 0; i < n; ++i) ring[i] = i;
  if (normal[axis] == 0.0) {  // degenerate (zero area): its triangles are never hit anyway
    fan(ring);
    return;
  }
  // Cyclic projection (drop axis, keep axis+1, axis+2): the 2D area has the sign of normal[axis].
  const double sign = normal[axis] > 0.0 ? 1.0 : -1.0;
  auto uv = [&](uint32_t i) {
    glm::dvec3 p(pts[i]);
    return glm::dvec2(p[(axis + 1) % 3], p[(axis + 2) % 3]);
  };
  auto orient = [&](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return sign * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  };
  size_t k = 0;
  while (ring.size() > 3) {
    const size_t m = ring.size();
    bool clipped = false;
    for (size_t attempt = 0; attempt < m && !clipped; ++attempt, k = (k + 1) % m) {
      uint32_t ia = ring[(k + m - 1) % m], ib = ring[k], ic = ring[(k + 1) % m];
      glm::dvec2 a = uv(ia), b = uv(ib), c = uv(ic);
      double o = orient(a, b, c);
      if (o < 0.0) continue;  // reflex corner
      bool ear = true;
      if (o > 0.0) {
        for (uint32_t j : ring) {
          if (j == ia || j == ib || j == ic) continue;
          glm::dvec2 q = uv(j);
          if (q == a || q == b || q == c) continue;  // a repeated vertex does not block the ear
          if (orient(a, b, q) >= 0.0 && orient(b, c, q) >= 0.0 && orient(c, a, q) >= 0.0) {
            ear = false;
            break;
          }
        }
        if (ear) out.insert(out.end(), {ia, ib, ic});
      }
      if (ear) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
        clipped = true;
        if (k >= ring.size()) k = 0;
        break;
      }
    }
    if (!clipped) {  // not a simple polygon (self-intersecting): a fan is as good as anything
      fan(ring);
      return;
    }
  }
  out.insert(out.end(), {ring[0], ring[1], ring[2]});
}

class NffParser {
 public:
  NffParser(std::string_view text, const std::string& name) : lex_(text), name_(name) {}

  Result<Scene> run() {
    scene_.source = name_;
    for (std::string_view kw = lex_.next(); !kw.empty(); kw = lex_.next()) {
      const int line = lex_.tokenLine();
      Status s = kw == "v"    ? parseView(line)
                 : kw == "b"  ? parseBackground(line)
                 : kw == "l"  ? parseLight(line)
                 : kw == "f"  ? parseMaterial(line)
                 : kw == "c"  ? parseCone(line)
                 : kw == "s"  ? parseSphere(line)
                 : kw == "p"  ? parsePolygon(line, false)
                 : kw == "pp" ? parsePolygon(line, true)
                              : fail(line, "unknown keyword '" + std::string(kw) + "'");
      if (!s) return s.error();
    }
    finish();
    return std::move(scene_);
  }

 private:
  Error fail(int line, const std::string& what) const {
    return Error{name_ + ":" + std::to_string(line) + ": " + what};
  }

  // Reads `count` numbers (on any lines); on failure `bad` is the offending token.
  NumberStatus floats(size_t count, float* out, std::string_view& bad) {
    for (size_t i = 0; i < count; ++i) {
      bad = lex_.next();
      NumberStatus st = parseFloat(bad, out[i]);
      if (st != NumberStatus::Ok) return st;
    }
    return NumberStatus::Ok;
  }

  Error notFinite(std::string_view token) const {
    return fail(lex_.tokenLine(), "'" + std::string(token) + "' is not a finite number");
  }

  // Reads `count` numbers after `keyword`; a missing or malformed one names the keyword's line.
  Status numbers(int line, std::string_view keyword, size_t count, float* out) {
    std::string_view bad;
    switch (floats(count, out, bad)) {
      case NumberStatus::Ok: return {};
      case NumberStatus::NotFinite: return notFinite(bad);
      default:
        return fail(line, "expected " + std::to_string(count) + " numbers after '" +
                              std::string(keyword) + "'");
    }
  }

  Status vec3(int line, std::string_view keyword, glm::vec3& v) {
    return numbers(line, keyword, 3, &v.x);
  }

  Status parseView(int line) {
    // The six entries in any order, each once (the SPD writes them in the documented order).
    static constexpr std::array<std::string_view, 6> kNames = {"from", "at", "up", "angle",
                                                               "hither", "resolution"};
    std::array<bool, 6> seen{};
    float angle = 0.0f, hither = 0.0f;
    Camera& cam = scene_.camera;
    for (size_t i = 0; i < kNames.size(); ++i) {
      std::string_view sub = lex_.next();
      const int subLine = lex_.tokenLine();
      size_t which = 0;
      while (which < kNames.size() && kNames[which] != sub) ++which;
      if (which == kNames.size() || seen[which]) {
        return fail(subLine, "expected from, at, up, angle, hither and resolution once each in "
                             "the 'v' block, got '" + std::string(sub) + "'");
      }
      seen[which] = true;
      Status s;
      switch (which) {
        case 0: s = vec3(subLine, sub, cam.position); break;
        case 1: s = vec3(subLine, sub, cam.target); break;
        case 2: s = vec3(subLine, sub, cam.up); break;
        case 3: s = numbers(subLine, sub, 1, &angle); break;
        case 4: s = numbers(subLine, sub, 1, &hither); break;
        default: s = parseResolution(subLine); break;
      }
      if (!s) return s;
      if (which == 3 && !(angle > 0.0f && angle < 180.0f)) {
        return fail(subLine, "angle must be between 0 and 180 degrees");
      }
      if (which == 4 && hither < 0.0f) return fail(subLine, "hither must not be negative");
    }
    glm::vec3 forward = cam.target - cam.position;
    if (glm::length(forward) == 0.0f) return fail(line, "'from' and 'at' are the same point");
    if (glm::length(glm::cross(forward, cam.up)) <= 1e-6f * glm::length(forward) * glm::length(cam.up)) {
      return fail(line, "'up' is zero or parallel to the view direction");
    }
    cam.verticalFovRadians = nffVerticalFovRadians(angle, scene_.settings.height);
    cam.focusDistance = glm::length(forward);
    scene_.hasCamera = true;
    return {};
  }

  Status parseResolution(int line) {
    uint32_t size[2];
    for (uint32_t& s : size) {
      // 16384 keeps width * height * samples far from overflow; no NFF scene comes close.
      if (!parseCount(lex_.next(), s) || s < 2 || s > 16384) {
        return fail(line, "expected 2 integers from 2 to 16384 after 'resolution'");
      }
    }
    scene_.settings.width = size[0];
    scene_.settings.height = size[1];
    return {};
  }

  Status parseBackground(int line) { return vec3(line, "b", scene_.background); }

  Status parseLight(int line) {
    // The colour is optional, so the light ends with its line (NFF-FORMAT.md §2).
    float v[6];
    size_t count = 0;
    while (!lex_.lineEnded()) {
      std::string_view tok = lex_.next();
      if (count == 6) return fail(line, "expected 3 or 6 numbers after 'l'");
      NumberStatus st = parseFloat(tok, v[count]);
      if (st == NumberStatus::NotFinite) return notFinite(tok);
      if (st != NumberStatus::Ok) return fail(line, "expected 3 or 6 numbers after 'l'");
      ++count;
    }
    if (count != 3 && count != 6) return fail(line, "expected 3 or 6 numbers after 'l'");
    glm::vec3 colour = count == 6 ? glm::vec3(v[3], v[4], v[5]) : glm::vec3(1.0f);
    // Intensity is set in finish(), once the number of lights is known.
    scene_.lights.push_back(makePointLight(glm::vec3(v[0], v[1], v[2]), colour, false));
    return {};
  }

  // f R G B Kd Ks Shine T ior, mapped as the SPD's own renderer-output code does (lib.c):
  //   diffuse = Kd * rgb; reflection = Ks (Ks is the mirror-ray weight in the SPD);
  //   specular = Ks, uncoloured: NFF has no separate highlight strength, and the SPD asks for
  //     Phong highlights on reflective surfaces (Shine 100000 = "no highlight" stays as written);
  //   phongExponent = Shine; transmission = T; ior as written when T > 0, else 1 (opaque SPD
  //   materials write ior 0, which means nothing). Classic Whitted: flags 0.
  Status parseMaterial(int line) {
    std::array<float, 8> f;
    CURTAIN_TRY(numbers(line, "f", 8, f.data()));
    if (f[6] > 0.0f && f[7] <= 0.0f) {
      return fail(line, "index of refraction must be positive when T > 0");
    }
    if (f[5] < 0.0f) return fail(line, "Shine must not be negative");
    auto [it, inserted] = materialIndex_.try_emplace(f, static_cast<uint32_t>(scene_.materials.size()));
    if (inserted) {
      Material m = makeDiffuseMaterial(glm::vec3(f[0], f[1], f[2]) * f[3], false);
      m.specular = glm::vec3(f[4]);
      m.reflection = glm::vec3(f[4]);
      m.phongExponent = f[5];
      m.transmission = glm::vec3(f[6]);
      m.ior = f[6] > 0.0f ? f[7] : 1.0f;
      if (f[6] > 0.0f && f[4] == 0.0f) {
        // "Every transmitter is also reflective" (SPD Readme): with no Ks of its own, a
        // transmitter reflects what the dielectric Fresnel equations give for its ior and
        // transmits the rest of T.
        m.reflection = glm::vec3(1.0f);
        m.flags |= gpu::MATERIAL_FRESNEL_DIELECTRIC;
      }
      scene_.materials.push_back(m);
      scene_.materialNames.push_back("nff f line " + std::to_string(line));
    }
    material_ = it->second;
    return {};
  }

  // Objects before any `f` get a plain white diffuse material (NFF names no default).
  uint32_t currentMaterial() {
    if (material_ == INVALID) {
      material_ = static_cast<uint32_t>(scene_.materials.size());
      scene_.materials.push_back(makeDiffuseMaterial(glm::vec3(1.0f), false));
      scene_.materialNames.push_back("nff default");
    }
    return material_;
  }

  void warnOnce(bool& flag, const std::string& what) {
    if (!flag) scene_.warnings.push_back(name_ + ": " + what);
    flag = true;
  }

  Status parseSphere(int line) {
    float v[4];
    CURTAIN_TRY(numbers(line, "s", 4, v));
    if (v[3] == 0.0f) return fail(line, "sphere radius must not be zero");
    if (v[3] < 0.0f) warnOnce(warnedInside_, "negative radii (inside-only surfaces) are traced as two-sided");
    scene_.spheres.push_back(SphereDesc{glm::vec3(v[0], v[1], v[2]), std::fabs(v[3]), currentMaterial()});
    return {};
  }

  Status parseCone(int line) {
    float v[8];
    CURTAIN_TRY(numbers(line, "c", 8, v));
    glm::vec3 base(v[0], v[1], v[2]), apex(v[4], v[5], v[6]);
    if (base == apex) return fail(line, "cone base and apex are the same point");
    if ((v[3] < 0.0f && v[7] > 0.0f) || (v[3] > 0.0f && v[7] < 0.0f)) {
      return fail(line, "cone radii must have the same sign");
    }
    if (v[3] == 0.0f && v[7] == 0.0f) return fail(line, "cone radii must not both be zero");
    if (v[3] < 0.0f || v[7] < 0.0f) {
      warnOnce(warnedInside_, "negative radii (inside-only surfaces) are traced as two-sided");
    }
    scene_.cones.push_back(ConeDesc{base, std::fabs(v[3]), apex, std::fabs(v[7]), currentMaterial()});
    return {};
  }

  Status parsePolygon(int line, bool withNormals) {
    const std::string kw = withNormals ? "pp" : "p";
    uint32_t count = 0;
    if (!parseCount(lex_.next(), count)) return fail(line, "expected a vertex count after '" + kw + "'");
    if (count < 3) return fail(line, "'" + kw + "' needs at least 3 vertices, got " + std::to_string(count));
    const size_t per = withNormals ? 6 : 3;
    // The count sizes the vertex arrays, so it is checked against the data first: a vertex takes
    // more than one byte (a short file that passes this fails below, naming what is missing).
    if (count > lex_.remaining()) {
      return fail(line, "'" + kw + " " + std::to_string(count) + "' gives more vertices than the " +
                            std::to_string(lex_.remaining()) + " bytes left in the file can hold");
    }
    polyPositions_.resize(count);
    polyNormals_.resize(withNormals ? count : 0);
    for (uint32_t i = 0; i < count; ++i) {
      float v[6];
      std::string_view bad;
      NumberStatus st = floats(per, v, bad);
      if (st == NumberStatus::NotFinite) return notFinite(bad);
      if (st != NumberStatus::Ok) {
        return fail(line, "expected " + std::to_string(count) + " vertices of " + std::to_string(per) +
                              " numbers after '" + kw + " " + std::to_string(count) + "'");
      }
      polyPositions_[i] = glm::vec3(v[0], v[1], v[2]);
      if (withNormals) polyNormals_[i] = glm::vec3(v[3], v[4], v[5]);
    }
    Mesh& mesh = meshFor(currentMaterial(), withNormals);
    const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), polyPositions_.begin(), polyPositions_.end());
    mesh.normals.insert(mesh.normals.end(), polyNormals_.begin(), polyNormals_.end());
    polyIndices_.clear();
    triangulate(polyPositions_, polyIndices_, ring_);
    for (uint32_t i : polyIndices_) mesh.indices.push_back(first + i);
    return {};
  }

  // The mesh of the current run of polygons, or a new one when the material or kind changes.
  Mesh& meshFor(uint32_t material, bool withNormals) {
    if (openMesh_ == INVALID || openMaterial_ != material || openHasNormals_ != withNormals) {
      openMesh_ = static_cast<uint32_t>(scene_.meshes.size());
      openMaterial_ = material;
      openHasNormals_ = withNormals;
      Mesh mesh;
      mesh.name = "nff polygons " + std::to_string(openMesh_);
      mesh.material = material;
      scene_.meshes.push_back(std::move(mesh));
      scene_.instances.push_back(MeshInstance{openMesh_, glm::mat4(1.0f)});
    }
    return scene_.meshes[openMesh_];
  }

  void finish() {
    const size_t n = scene_.lights.size();
    const float share = n == 0 ? 0.0f : std::sqrt(static_cast<float>(n)) / (2.0f * static_cast<float>(n));
    for (Light& l : scene_.lights) l.intensity *= share;
    scene_.ambient = glm::vec3(share);
    if (!scene_.hasCamera) frameSceneBounds(scene_);
  }

  static constexpr uint32_t INVALID = 0xFFFFFFFFu;
  Lexer lex_;
  const std::string& name_;
  Scene scene_;
  std::map<std::array<float, 8>, uint32_t> materialIndex_;
  uint32_t material_ = INVALID;
  uint32_t openMesh_ = INVALID;
  uint32_t openMaterial_ = INVALID;
  bool openHasNormals_ = false;
  bool warnedInside_ = false;
  std::vector<glm::vec3> polyPositions_, polyNormals_;
  std::vector<uint32_t> polyIndices_, ring_;
};

}  // namespace

float nffVerticalFovRadians(float angleDegrees, uint32_t height) {
  double halfTan = std::tan(0.5 * static_cast<double>(angleDegrees) * 3.14159265358979323846 / 180.0);
  if (height > 1) halfTan *= static_cast<double>(height) / static_cast<double>(height - 1);
  return static_cast<float>(2.0 * std::atan(halfTan));
}

Result<Scene> parseNff(std::string_view text, const std::string& name) {
  return NffParser(text, name).run();
}

Result<Scene> loadNff(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(path.string(), "file not found");
  if (!std::filesystem::is_regular_file(path, ec)) return makeError(path.string(), "cannot open file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return makeError(path.string(), "cannot open file");
  std::string text(static_cast<size_t>(in.tellg()), '\0');
  in.seekg(0);
  if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) {
    return makeError(path.string(), "cannot read file");
  }
  return parseNff(text, path.string());
}

}  // namespace curtain
