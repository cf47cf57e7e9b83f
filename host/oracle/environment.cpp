#include "environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace curtain::oracle {
namespace {

constexpr double kPi = std::numbers::pi;

// d turned by angle a about +Y, right-handed: x' = x cos a + z sin a, z' = -x sin a + z cos a.
glm::dvec3 rotateY(const glm::dvec3& d, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {d.x * c + d.z * s, d.y, -d.x * s + d.z * c};
}

// sin(pi v) for v in [0, 1], exactly 0 at both ends.
double sinPiV(double v) { return std::sin(kPi * std::min(v, 1.0 - v)); }

// Index k in [0, n - 1] with cdf[k] <= u < cdf[k + 1] (k = n - 1 for u = 1), and the fraction
// of the way through that step.
uint32_t invertCdf(const double* cdf, uint32_t n, double u, double& fraction) {
  const double* it = std::upper_bound(cdf, cdf + n + 1, u);
  int64_t k = int64_t(it - cdf) - 1;
  k = std::clamp<int64_t>(k, 0, int64_t(n) - 1);
  fraction = std::clamp((u - cdf[k]) / (cdf[k + 1] - cdf[k]), 0.0, 1.0);
  return uint32_t(k);
}

// out = {0, w0 / W, (w0 + w1) / W, ..., 1}.
void cdfOf(const std::vector<double>& w, std::vector<double>& out) {
  double total = 0.0;
  for (double x : w) total += x;
  out.push_back(0.0);
  double sum = 0.0;
  for (size_t k = 0; k + 1 < w.size(); ++k) {
    sum += w[k];
    out.push_back(sum / total);
  }
  out.push_back(1.0);
}

}  // namespace

glm::dvec2 environmentUv(const glm::dvec3& d, double rotationRadians) {
  const glm::dvec3 m = rotateY(d, -rotationRadians);
  double u = 0.0;
  if (m.x != 0.0 || m.z != 0.0) {
    u = std::atan2(m.x, -m.z) / (2.0 * kPi);
    if (u < 0.0) u += 1.0;
    if (u >= 1.0) u = 0.0;
  }
  const double v = std::acos(std::clamp(m.y / glm::length(m), -1.0, 1.0)) / kPi;
  return {u, v};
}

glm::dvec3 environmentDirection(const glm::dvec2& uv, double rotationRadians) {
  const double sinTheta = sinPiV(uv.y), cosTheta = std::cos(kPi * uv.y);
  const double phi = 2.0 * kPi * uv.x;
  const glm::dvec3 m(sinTheta * std::sin(phi), cosTheta, -sinTheta * std::cos(phi));
  return rotateY(m, rotationRadians);
}

Environment Environment::constant(const glm::dvec3& radiance) {
  Environment e;
  e.kind_ = gpu::ENV_CONSTANT;
  e.radiance_ = radiance;
  return e;
}

Environment Environment::fromMap(const EnvironmentMap& map, const glm::dvec3& scale,
                                 double rotationRadians) {
  Environment e;
  e.kind_ = gpu::ENV_MAP;
  e.radiance_ = scale;
  e.rotation_ = rotationRadians;
  const uint32_t W = map.width, H = map.height;
  e.width_ = W;
  e.height_ = H;
  e.texels_.assign(map.texels.begin(), map.texels.end());

  std::vector<double> y709(e.texels_.size());
  bool black = true;
  for (size_t i = 0; i < y709.size(); ++i) {
    const glm::dvec3 c = scale * e.texels_[i];
    y709[i] = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    if (y709[i] > 0.0) black = false;
  }
  if (black) y709.assign(y709.size(), 1.0);
  // Average of the bilinear luminance over each texel's cell: on each half of the cell the
  // interpolant runs linearly from the texel to half-way to its neighbour, so per axis the
  // average is 3/4 the texel + 1/8 each neighbour (u wraps, v clamps).
  {
    std::vector<double> avg(y709.size());
    auto at = [&](int64_t x, int64_t y) {
      x = ((x % W) + W) % W;
      y = std::clamp<int64_t>(y, 0, H - 1);
      return y709[size_t(y * W + x)];
    };
    for (int64_t y = 0; y < int64_t(H); ++y) {
      for (int64_t x = 0; x < int64_t(W); ++x) {
        auto row = [&](int64_t yy) {
          return 0.75 * at(x, yy) + 0.125 * (at(x - 1, yy) + at(x + 1, yy));
        };
        avg[size_t(y * W + x)] = 0.75 * row(y) + 0.125 * (row(y - 1) + row(y + 1));
      }
    }
    y709 = std::move(avg);
  }

  const double eps = double(gpu::ENV_PDF_FLOOR);
  std::vector<double> rows(H), inRow(W);
  for (uint32_t y = 0; y < H; ++y) {
    const double* lum = &y709[size_t(y) * W];
    double sum = 0.0;
    for (uint32_t x = 0; x < W; ++x) sum += lum[x];
    for (uint32_t x = 0; x < W; ++x) inRow[x] = sum > 0.0 ? lum[x] + eps * sum / W : 1.0;
    cdfOf(inRow, e.conditionalCdf_);
    rows[y] = std::sin(kPi * (y + 0.5) / H) * sum;
  }
  double mean = 0.0;
  for (double r : rows) mean += r / H;
  for (double& r : rows) r += eps * mean;
  cdfOf(rows, e.marginalCdf_);
  return e;
}

glm::dvec3 Environment::texel(int64_t x, int64_t y) const {
  const int64_t W = width_, H = height_;
  x = ((x % W) + W) % W;
  y = std::clamp<int64_t>(y, 0, H - 1);
  return texels_[size_t(y * W + x)];
}

glm::dvec3 Environment::radiance(const glm::dvec3& d) const {
  if (kind_ == gpu::ENV_CONSTANT) return radiance_;
  if (kind_ != gpu::ENV_MAP) return glm::dvec3(0.0);
  const glm::dvec2 uv = environmentUv(d, rotation_);
  const double fx = uv.x * width_ - 0.5, fy = uv.y * height_ - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const double tx = fx - x0, ty = fy - y0;
  const int64_t ix = int64_t(x0), iy = int64_t(y0);
  const glm::dvec3 top = (1.0 - tx) * texel(ix, iy) + tx * texel(ix + 1, iy);
  const glm::dvec3 bottom = (1.0 - tx) * texel(ix, iy + 1) + tx * texel(ix + 1, iy + 1);
  return radiance_ * ((1.0 - ty) * top + ty * bottom);
}

double Environment::texelProbability(uint32_t x, uint32_t y) const {
  const double* row = &conditionalCdf_[size_t(y) * (width_ + 1)];
  return (marginalCdf_[y + 1] - marginalCdf_[y]) * (row[x + 1] - row[x]);
}

EnvironmentSample Environment::sample(const glm::dvec2& u) const {
  EnvironmentSample s;
  if (kind_ == gpu::ENV_CONSTANT) {
    const double cosTheta = 1.0 - 2.0 * u.y;
    const double sinTheta = 2.0 * std::sqrt(std::max(0.0, u.y * (1.0 - u.y)));
    const double phi = 2.0 * kPi * u.x;
    s.direction = {sinTheta * std::sin(phi), cosTheta, -sinTheta * std::cos(phi)};
    s.pdf = 1.0 / (4.0 * kPi);
    s.radiance = radiance_;
    return s;
  }
  if (kind_ != gpu::ENV_MAP) {
    s.direction = {0.0, 1.0, 0.0};
    return s;
  }
  double fy = 0.0, fx = 0.0;
  const uint32_t y = invertCdf(marginalCdf_.data(), height_, u.y, fy);
  const uint32_t x = invertCdf(&conditionalCdf_[size_t(y) * (width_ + 1)], width_, u.x, fx);
  const glm::dvec2 uv((x + fx) / width_, (y + fy) / height_);
  s.direction = environmentDirection(uv, rotation_);
  s.uv = uv;
  s.texel = {x, y};
  const double sinTheta = sinPiV(uv.y);
  if (sinTheta >= double(gpu::ENV_MIN_SIN_THETA)) {
    s.pdf = texelProbability(x, y) * width_ * height_ / (2.0 * kPi * kPi * sinTheta);
  }
  s.radiance = radiance(s.direction);
  return s;
}

double Environment::pdf(const glm::dvec3& d) const {
  if (kind_ == gpu::ENV_CONSTANT) return 1.0 / (4.0 * kPi);
  if (kind_ != gpu::ENV_MAP) return 0.0;
  const double sinTheta = std::sqrt(d.x * d.x + d.z * d.z) / glm::length(d);
  if (!(sinTheta >= double(gpu::ENV_MIN_SIN_THETA))) return 0.0;
  const glm::dvec2 uv = environmentUv(d, rotation_);
  const uint32_t x = std::min(uint32_t(uv.x * width_), width_ - 1);
  const uint32_t y = std::min(uint32_t(uv.y * height_), height_ - 1);
  return texelProbability(x, y) * width_ * height_ / (2.0 * kPi * kPi * sinTheta);
}

}  // namespace curtain::oracle
