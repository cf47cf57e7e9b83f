#include "heightfield_files.h"

#include <stb_image.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>

#include "../texture/image_limits.h"

namespace curtain {

namespace {

// Reads the PGM header's whitespace-separated tokens, skipping comments, and knows its line.
class PgmReader {
 public:
  PgmReader(const std::string& bytes, const std::string& file) : b_(bytes), file_(file) {}

  Error errorAtLine(const std::string& what) const {
    return makeError(file_, "line " + std::to_string(line_) + ": " + what);
  }

  // The next token, or "" at the end of the data.
  std::string token() {
    skipSpaceAndComments();
    size_t start = pos_;
    while (pos_ < b_.size() && !isSpace(b_[pos_]) && b_[pos_] != '#') ++pos_;
    return b_.substr(start, pos_ - start);
  }

  // A decimal integer in [lo, hi] named `what`.
  Result<uint32_t> integer(const char* what, uint32_t lo, uint32_t hi) {
    std::string t = token();
    const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
    if (t.empty()) return errorAtLine(std::string("unexpected end of file, expected ") + what);
    bool digits = t.size() <= 9 && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    uint32_t v = digits ? uint32_t(std::stoul(t)) : 0;
    if (!digits || v < lo || v > hi) {
      return errorAtLine(std::string("expected ") + what + " (an integer " + range + "), got \"" +
                         t.substr(0, 20) + "\"");
    }
    return v;
  }

  size_t pos() const { return pos_; }
  void skip(size_t n) { pos_ += n; }
  const std::string& bytes() const { return b_; }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
  void skipSpaceAndComments() {
    while (pos_ < b_.size()) {
      if (b_[pos_] == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
      } else if (isSpace(b_[pos_])) {
        if (b_[pos_] == '\n') ++line_;
        ++pos_;
      } else {
        break;
      }
    }
  }

  const std::string& b_;
  const std::string& file_;
  size_t pos_ = 0;
  uint32_t line_ = 1;
};

Result<std::string> readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(path.string(), "cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Status checkSize(uint32_t w, uint32_t h, const std::function<Error(const std::string&)>& fail) {
  if (w < 2 || h < 2) {
    return fail("a height field needs at least 2 x 2 samples, got " + std::to_string(w) + " x " +
                std::to_string(h));
  }
  if (w > kMaxHeightfieldSide || h > kMaxHeightfieldSide) {
    return fail(std::to_string(w) + " x " + std::to_string(h) + " samples exceed the limit of " +
                std::to_string(kMaxHeightfieldSide) + " per side");
  }
  return {};
}

}  // namespace

Result<HeightSamples> parsePgm(const std::string& bytes, const std::string& file) {
  PgmReader r(bytes, file);
  const std::string magic = r.token();
  if (magic != "P2" && magic != "P5") {
    return r.errorAtLine("not a PGM file (magic number must be P2 or P5, got \"" +
                         magic.substr(0, 8) + "\")");
  }
  Result<uint32_t> w = r.integer("the width", 1, 1u << 30);
  if (!w) return w.error();
  Result<uint32_t> h = r.integer("the height", 1, 1u << 30);
  if (!h) return h.error();
  CURTAIN_TRY(checkSize(w.value(), h.value(), [&](const std::string& m) { return r.errorAtLine(m); }));
  Result<uint32_t> maxval = r.integer("the maxval", 1, 65535);
  if (!maxval) return maxval.error();
  HeightSamples out;
  out.width = w.value();
  out.height = h.value();
  const size_t count = size_t(out.width) * out.height;
  // The header's count is checked against the data before it sizes the samples: a P2 sample
  // takes at least 2 bytes (a digit and a separator); P5's raster is checked below.
  const size_t left = bytes.size() - std::min(r.pos(), bytes.size());
  if (magic == "P2" && count > (left + 1) / 2) {
    return r.errorAtLine(std::to_string(out.width) + " x " + std::to_string(out.height) +
                         " samples cannot fit in the " + std::to_string(left) +
                         " bytes left in the file");
  }
  const float scale = 1.0f / float(maxval.value());
  if (magic == "P2") {
    out.heights.resize(count);
    for (size_t i = 0; i < count; ++i) {
      std::string what = "sample " + std::to_string(i) + " (x " + std::to_string(i % out.width) +
                         ", z " + std::to_string(i / out.width) + ")";
      Result<uint32_t> v = r.integer(what.c_str(), 0, maxval.value());
      if (!v) return v.error();
      out.heights[i] = float(v.value()) * scale;
    }
    return out;
  }
  // P5: exactly one whitespace byte separates the maxval from the raster.
  r.skip(1);
  const size_t bytesPer = maxval.value() < 256 ? 1 : 2;
  const size_t start = r.pos();
  const size_t available = start <= bytes.size() ? (bytes.size() - start) / bytesPer : 0;
  if (available < count) {
    return makeError(file, "byte " + std::to_string(bytes.size()) + ": the raster ends after " +
                               std::to_string(available) + " of " + std::to_string(count) +
                               " samples (" + std::to_string(bytesPer * 8) + "-bit)");
  }
  out.heights.resize(count);
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + start);
  for (size_t i = 0; i < count; ++i) {
    const uint32_t v = bytesPer == 1 ? p[i] : (uint32_t(p[2 * i]) << 8) | p[2 * i + 1];
    if (v > maxval.value()) {
      return makeError(file, "byte " + std::to_string(start + i * bytesPer) + ": sample " +
                                 std::to_string(i) + " is " + std::to_string(v) +
                                 ", above the maxval " + std::to_string(maxval.value()));
    }
    out.heights[i] = float(v) * scale;
  }
  return out;
}

Result<HeightSamples> loadPgm(const std::filesystem::path& path) {
  Result<std::string> bytes = readFile(path);
  if (!bytes) return bytes.error();
  return parsePgm(bytes.value(), path.string());
}

Result<HeightSamples> loadPng16(const std::filesystem::path& path) {
  Result<std::string> bytes = readFile(path);
  if (!bytes) return bytes.error();
  const std::string& b = bytes.value();
  int w = 0, h = 0, channels = 0;
  // The header's size is checked before stb_image allocates for it (texture/image_limits.h).
  CURTAIN_TRY(checkStbImageHeader(reinterpret_cast<const stbi_uc*>(b.data()), b.size(),
                                  kMaxHeightfieldSide, kMaxHeightfieldSide, path.string()));
  std::unique_ptr<stbi_us, void (*)(void*)> data(
      stbi_load_16_from_memory(reinterpret_cast<const stbi_uc*>(b.data()), int(b.size()), &w, &h,
                               &channels, 1),
      stbi_image_free);
  if (!data) return makeError(path.string(), std::string("cannot read PNG: ") + stbi_failure_reason());
  CURTAIN_TRY(checkSize(uint32_t(w), uint32_t(h),
                        [&](const std::string& m) { return makeError(path.string(), m); }));
  HeightSamples out;
  out.width = uint32_t(w);
  out.height = uint32_t(h);
  out.heights.resize(size_t(w) * h);
  for (size_t i = 0; i < out.heights.size(); ++i) out.heights[i] = float(data.get()[i]) / 65535.0f;
  return out;
}

Result<HeightSamples> loadHeightMap(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".pgm") return loadPgm(path);
  if (ext == ".png") return loadPng16(path);
  return makeError(path.string(), "unknown height map format \"" + ext +
                                      "\" (expected .png (16-bit grey) or .pgm)");
}

}  // namespace curtain
