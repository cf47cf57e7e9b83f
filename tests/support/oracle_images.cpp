#include "oracle_images.h"

namespace curtain::test {

std::vector<glm::dvec3> toDouble(const LinearImage& image) {
  return std::vector<glm::dvec3>(image.pixels.begin(), image.pixels.end());
}

ImageDiff compareImages(const LinearImage& gpu, const oracle::OracleImage& ref) {
  return compareImages(toDouble(gpu), ref.pixels);
}

LinearImage toLinear(const oracle::OracleImage& image) {
  LinearImage out{image.width, image.height, {}};
  out.pixels.reserve(image.pixels.size());
  for (const glm::dvec3& p : image.pixels) out.pixels.push_back(glm::vec3(p));
  return out;
}

}  // namespace curtain::test
