#include "hf_support.h"

#include <array>
#include <fstream>

#include "core/heightfield/heightfield_generators.h"

namespace curtain::test {

Scene makeHeightfieldScene(const HeightSamples& samples, float size, float heightScale,
                           bool quadtree) {
  Scene s;
  s.source = "<test: height field>";
  Material m = makeDiffuseMaterial(glm::vec3(0.7f, 0.6f, 0.5f), false);
  m.specular = glm::vec3(0.2f);
  m.phongExponent = 20.0f;
  s.materials.push_back(m);
  s.materialNames.push_back("ground");
  HeightfieldDesc h;
  h.width = samples.width;
  h.height = samples.height;
  h.heights = samples.heights;
  h.origin = glm::vec3(-0.5f * size, 0.0f, -0.5f * size);
  h.extent = glm::vec2(size);
  h.heightScale = heightScale;
  h.minMaxQuadtree = quadtree;
  s.heightfields.push_back(h);
  s.lights.push_back(makePointLight(glm::vec3(2.0f, 6.0f, 3.0f), glm::vec3(0.6f), false));
  s.lights.push_back(makeDirectionalLight(glm::normalize(glm::vec3(-1.0f, -0.6f, -0.4f)), glm::vec3(0.5f)));
  s.background = glm::vec3(0.3f, 0.4f, 0.6f);
  s.camera.position = glm::vec3(0.0f, 0.55f * size, 0.85f * size);
  s.camera.target = glm::vec3(0.0f, 0.1f * heightScale, 0.0f);
  s.camera.verticalFovRadians = 0.9f;
  s.hasCamera = true;
  return s;
}

HeightSamples fbmSamples(uint32_t side, uint32_t seed, uint32_t octaves) {
  HeightfieldGenerator g;
  g.type = "fbm";
  g.width = g.height = side;
  g.seed = seed;
  g.octaves = octaves;
  g.frequency = 3.0f;
  return generateHeightfield(g).value();
}

namespace {

uint32_t crc32(const std::string& data) {
  static std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : data) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void put32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s.push_back(char((v >> (8 * i)) & 0xFF));
}

void chunk(std::string& png, const char* type, const std::string& data) {
  put32(png, uint32_t(data.size()));
  std::string body = std::string(type, 4) + data;
  png += body;
  put32(png, crc32(body));
}

}  // namespace

void writeGrey16Png(const std::filesystem::path& path, uint32_t width, uint32_t height,
                    const std::vector<uint16_t>& samples) {
  std::string raw;
  for (uint32_t y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (uint32_t x = 0; x < width; ++x) {
      uint16_t v = samples[size_t(y) * width + x];
      raw.push_back(char(v >> 8));
      raw.push_back(char(v & 0xFF));
    }
  }
  std::string z = "\x78\x01";
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  for (size_t off = 0; off < raw.size() || off == 0; off += 65535) {
    const size_t n = std::min<size_t>(65535, raw.size() - off);
    const bool last = off + n >= raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(char(n & 0xFF));
    z.push_back(char(n >> 8));
    z.push_back(char(~n & 0xFF));
    z.push_back(char((~n >> 8) & 0xFF));
    z += raw.substr(off, n);
    if (last) break;
  }
  put32(z, (b << 16) | a);
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr += std::string("\x10\x00\x00\x00\x00", 5);  // 16 bits, grey, deflate, no filter, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  writeFile(path, png);
}

void writeFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

}  // namespace curtain::test
