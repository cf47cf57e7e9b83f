#include "json_dispersion.h"

#include <cmath>
#include <string>

#include "../spectral/dispersion.h"
#include "../spectral/spectrum.h"

namespace curtain {
namespace {

// The model's IOR over the sampled wavelengths (1 nm steps): finite and >= 1.
Status checkIorRange(const JsonNode& node, const gpu::MaterialDispersion& d) {
  for (double l = spectral::kLambdaMinNm; l <= spectral::kLambdaMaxNm; l += 1.0) {
    const double l2 = l * l * 1e-6;
    if (d.model == gpu::DISPERSION_SELLMEIER) {
      double n2 = 1.0;
      for (int i = 0; i < 3; ++i) n2 += double(d.b[i]) * l2 / (l2 - double(d.c[i]));
      if (!std::isfinite(n2) || n2 < 1.0) {
        return node.error("the index of refraction is not a finite number >= 1 at " +
                          std::to_string(int(l)) + " nm");
      }
    } else if (!std::isfinite(spectral::dispersiveIor(d, 1.0, l))) {
      return node.error("the index of refraction is not finite at " + std::to_string(int(l)) +
                        " nm");
    }
  }
  return {};
}

}  // namespace

Result<gpu::MaterialDispersion> parseJsonDispersion(const JsonNode& node, float ior) {
  if (!node.value.is_object() || node.value.size() != 1) {
    return node.error(
        "expected an object with one of \"glass\", \"sellmeier\", \"cauchy\", "
        "\"abbe\", got " +
        describeJson(node.value));
  }
  CURTAIN_TRY(checkKeys(node, {"glass", "sellmeier", "cauchy", "abbe"}));
  gpu::MaterialDispersion d{};
  if (node.has("glass")) {
    const JsonNode g = node.child("glass");
    Result<std::string> name = readString(g);
    if (!name) return name.error();
    std::optional<gpu::MaterialDispersion> glass = spectral::namedGlass(name.value());
    if (!glass) {
      std::string valid;
      for (const std::string& n : spectral::namedGlassNames())
        valid += (valid.empty() ? "" : ", ") + n;
      return g.error("unknown glass '" + name.value() + "' (valid: " + valid + ")");
    }
    d = *glass;
  } else if (node.has("sellmeier")) {
    const JsonNode s = node.child("sellmeier");
    CURTAIN_TRY(checkKeys(s, {"B", "C"}));
    CURTAIN_TRY(requireKey(s, "B"));
    CURTAIN_TRY(requireKey(s, "C"));
    Result<std::vector<float>> b = readNumbers(s.child("B"), 3);
    if (!b) return b.error();
    Result<std::vector<float>> c = readNumbers(s.child("C"), 3);
    if (!c) return c.error();
    for (size_t i = 0; i < 3; ++i) {
      if (c.value()[i] < 0.0f) {
        return s.child("C").element(i).error("expected a number >= 0 (um^2), got " +
                                             describeJson(s.child("C").element(i).value));
      }
    }
    d.model = gpu::DISPERSION_SELLMEIER;
    d.b = glm::vec3(b.value()[0], b.value()[1], b.value()[2]);
    d.c = glm::vec3(c.value()[0], c.value()[1], c.value()[2]);
  } else if (node.has("cauchy")) {
    const JsonNode c = node.child("cauchy");
    const size_t count = c.value.is_array() && c.value.size() == 3 ? 3 : 2;
    Result<std::vector<float>> k = readNumbers(c, count);
    if (!k)
      return c.error("expected an array of 2 or 3 numbers [A, B(, C)], got " +
                     describeJson(c.value));
    d.model = gpu::DISPERSION_CAUCHY;
    d.b = glm::vec3(k.value()[0], k.value()[1], count == 3 ? k.value()[2] : 0.0f);
  } else {
    Result<float> v = readPositive(node.child("abbe"));
    if (!v) return v.error();
    d = spectral::abbeDispersion(ior, v.value());
  }
  CURTAIN_TRY(checkIorRange(node, d));
  return d;
}

}  // namespace curtain
