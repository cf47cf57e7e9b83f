#include "dispersion.h"

#include <algorithm>
#include <cmath>

namespace curtain::spectral {

double dispersiveIor(const gpu::MaterialDispersion& d, double ior, double lambdaNm) {
  const double l2 = (lambdaNm * 1e-3) * (lambdaNm * 1e-3);  // um^2
  if (d.model == gpu::DISPERSION_SELLMEIER) {
    double n2 = 1.0;
    for (int i = 0; i < 3; ++i) n2 += double(d.b[i]) * l2 / (l2 - double(d.c[i]));
    return std::sqrt(std::max(n2, 1.0));
  }
  if (d.model == gpu::DISPERSION_CAUCHY) {
    return std::max(double(d.b.x) + double(d.b.y) / l2 + double(d.b.z) / (l2 * l2), 1.0);
  }
  return ior;
}

namespace {
gpu::MaterialDispersion sellmeier(glm::vec3 b, glm::vec3 c) {
  gpu::MaterialDispersion d{};
  d.model = gpu::DISPERSION_SELLMEIER;
  d.b = b;
  d.c = c;
  return d;
}
}  // namespace

std::optional<gpu::MaterialDispersion> namedGlass(const std::string& name) {
  if (name == "BK7") {
    return sellmeier({1.03961212f, 0.231792344f, 1.01046945f},
                     {0.00600069867f, 0.0200179144f, 103.560653f});
  }
  if (name == "SF11") {
    return sellmeier({1.73759695f, 0.313747346f, 1.89878101f},
                     {0.013188707f, 0.0623068142f, 155.23629f});
  }
  if (name == "fused-silica") {  // C_i = (0.0684043, 0.1162414, 9.896161 um)^2
    return sellmeier({0.6961663f, 0.4079426f, 0.8974794f},
                     {0.0684043f * 0.0684043f, 0.1162414f * 0.1162414f, 9.896161f * 9.896161f});
  }
  if (name == "diamond") {  // n^2 - 1 = 0.3306 l^2 / (l^2 - 0.175^2) + 4.3356 l^2 / (l^2 - 0.106^2)
    return sellmeier({0.3306f, 4.3356f, 0.0f}, {0.175f * 0.175f, 0.106f * 0.106f, 0.0f});
  }
  return std::nullopt;
}

std::vector<std::string> namedGlassNames() { return {"BK7", "SF11", "fused-silica", "diamond"}; }

gpu::MaterialDispersion abbeDispersion(double ior, double abbe) {
  // n = A + B / l^2 with l in um: B_nm = (n_d - 1) / V_d * 523655 nm^2, B_um = B_nm * 1e-6, and
  // A = n_d - (n_d - 1) / V_d * 1.5168.
  const double k = (ior - 1.0) / abbe;
  gpu::MaterialDispersion d{};
  d.model = gpu::DISPERSION_CAUCHY;
  d.b = glm::vec3(float(ior - k * 1.5168), float(k * 523655.0 * 1e-6), 0.0f);
  return d;
}

}  // namespace curtain::spectral
