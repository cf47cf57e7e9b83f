#include "json_media.h"

#include <cmath>
#include <string>

namespace curtain {
namespace {

// "phase" and "g" of either form.
Status readPhase(const JsonNode& node, gpu::Medium& m) {
  std::string phase = "isotropic";
  CURTAIN_TRY(readOptionalKey(node, "phase", phase, [](const JsonNode& n) {
    return readChoice(n, {"isotropic", "rayleigh", "henyey-greenstein", "mie"});
  }));
  m.phase = phase == "rayleigh"            ? gpu::PHASE_RAYLEIGH
            : phase == "henyey-greenstein" ? gpu::PHASE_HENYEY_GREENSTEIN
            : phase == "mie"               ? gpu::PHASE_CORNETTE_SHANKS
                                           : gpu::PHASE_ISOTROPIC;
  const bool takesG = m.phase == gpu::PHASE_HENYEY_GREENSTEIN || m.phase == gpu::PHASE_CORNETTE_SHANKS;
  if (node.has("g") && !takesG) {
    return node.child("g").error("only the \"henyey-greenstein\" and \"mie\" phase functions take "
                                 "\"g\" (phase is \"" + phase + "\")");
  }
  m.g = 0.0f;
  CURTAIN_TRY(readOptionalKey(node, "g", m.g, [](const JsonNode& n) -> Result<float> {
    Result<float> g = readNumber(n);
    if (!g || !(std::abs(g.value()) < 1.0f)) {
      return n.error("expected a number in (-1, 1), got " + describeJson(n.value));
    }
    return g;
  }));
  return {};
}

}  // namespace

Result<gpu::Medium> parseJsonGlobalMedium(const JsonNode& node) {
  CURTAIN_TRY(checkKeys(node, {"absorption", "scattering", "phase", "g", "ball"}));
  gpu::Medium m{};
  CURTAIN_TRY(readOptionalKey(node, "absorption", m.sigmaA, readColor));
  CURTAIN_TRY(readOptionalKey(node, "scattering", m.sigmaS, readColor));
  CURTAIN_TRY(readPhase(node, m));
  if (node.has("ball")) {
    const JsonNode ball = node.child("ball");
    CURTAIN_TRY(checkKeys(ball, {"center", "radius"}));
    CURTAIN_TRY(readRequiredKey(ball, "center", m.center, readVec3));
    CURTAIN_TRY(readRequiredKey(ball, "radius", m.radius, readPositive));
  }
  return m;
}

Result<gpu::Medium> parseJsonInteriorMedium(const JsonNode& node) {
  CURTAIN_TRY(checkKeys(node, {"scattering", "phase", "g"}));
  gpu::Medium m{};
  CURTAIN_TRY(readOptionalKey(node, "scattering", m.sigmaS, readColor));
  CURTAIN_TRY(readPhase(node, m));
  return m;
}

}  // namespace curtain
