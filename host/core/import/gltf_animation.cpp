#include "gltf_animation.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf_accessor.h"

namespace curtain {

namespace {

// Fine steps per shutter for measuring the rotation an animation sweeps (segmentsFor).
constexpr uint32_t kSweepSteps = 256;

glm::dquat quatOf(const glm::dvec4& v) {  // glTF order (x, y, z, w)
  const glm::dquat q(v.w, v.x, v.y, v.z);
  const double len = glm::length(q);
  return len > 0.0 ? q / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

// An accessor's floats with its message placed after the sampler's (readAccessorFloats names the
// file first, which the sampler's place already does).
Result<std::vector<float>> samplerFloats(const tinygltf::Model& model, int accessor, int width,
                                         const std::string& where) {
  Result<std::vector<float>> v = readAccessorFloats(model, accessor, width, "");
  if (v) return v;
  std::string message = v.error().message;
  if (message.rfind(": ", 0) == 0) message = message.substr(2);
  return makeError(where, message);
}

}  // namespace

Result<GltfAnimation> GltfAnimation::read(const tinygltf::Model& model, const std::string& file,
                                          std::vector<std::string>& warnings) {
  GltfAnimation out;
  size_t ignored = 0;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& anim = model.animations[a];
    const std::string animPlace = file + ": animation " + std::to_string(a);
    std::vector<std::pair<int, std::string>> targets;
    for (size_t c = 0; c < anim.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = anim.channels[c];
      const std::string where = animPlace + " channel " + std::to_string(c);
      if (ch.target_path == "weights") {
        ++ignored;
        continue;
      }
      Channel channel;
      if (ch.target_path == "translation") channel.path = Path::Translation;
      else if (ch.target_path == "rotation") channel.path = Path::Rotation;
      else if (ch.target_path == "scale") channel.path = Path::Scale;
      else return makeError(where, "unknown target path \"" + ch.target_path + "\"");
      if (ch.target_node < 0 || static_cast<size_t>(ch.target_node) >= model.nodes.size()) {
        return makeError(where, "target node " + std::to_string(ch.target_node) +
                                    " is out of range (" + std::to_string(model.nodes.size()) +
                                    " nodes)");
      }
      if (model.nodes[static_cast<size_t>(ch.target_node)].matrix.size() == 16) {
        return makeError(where, "target node " + std::to_string(ch.target_node) +
                                    " has a matrix, which must not be animated (spec 3.11)");
      }
      const std::pair<int, std::string> target{ch.target_node, ch.target_path};
      if (std::find(targets.begin(), targets.end(), target) != targets.end()) {
        return makeError(where, "targets node " + std::to_string(ch.target_node) + " " +
                                    ch.target_path + " a second time");
      }
      targets.push_back(target);
      channel.node = ch.target_node;
      if (ch.sampler < 0 || static_cast<size_t>(ch.sampler) >= anim.samplers.size()) {
        return makeError(where, "sampler " + std::to_string(ch.sampler) + " is out of range (" +
                                    std::to_string(anim.samplers.size()) + " samplers)");
      }
      const tinygltf::AnimationSampler& s = anim.samplers[static_cast<size_t>(ch.sampler)];
      const std::string samplerPlace = animPlace + " sampler " + std::to_string(ch.sampler);
      if (s.interpolation == "LINEAR") channel.interpolation = Interpolation::Linear;
      else if (s.interpolation == "STEP") channel.interpolation = Interpolation::Step;
      else if (s.interpolation == "CUBICSPLINE") channel.interpolation = Interpolation::CubicSpline;
      else return makeError(samplerPlace, "unknown interpolation \"" + s.interpolation + "\"");
      Result<std::vector<float>> times = samplerFloats(model, s.input, 1, samplerPlace + ": input");
      if (!times) return times.error();
      channel.times = std::move(times.value());
      if (channel.times.empty()) return makeError(samplerPlace, "input accessor has no key times");
      for (size_t i = 0; i < channel.times.size(); ++i) {
        if (!std::isfinite(channel.times[i]) || (i > 0 && !(channel.times[i] > channel.times[i - 1]))) {
          return makeError(samplerPlace, "input key times must increase strictly (key " +
                                             std::to_string(i) + ")");
        }
      }
      const int width = channel.path == Path::Rotation ? 4 : 3;
      Result<std::vector<float>> values = samplerFloats(model, s.output, width, samplerPlace + ": output");
      if (!values) return values.error();
      channel.values = std::move(values.value());
      const size_t perKey = channel.interpolation == Interpolation::CubicSpline ? 3 : 1;
      const size_t elements = channel.values.size() / static_cast<size_t>(width);
      if (elements != perKey * channel.times.size()) {
        return makeError(samplerPlace, "output accessor " + std::to_string(s.output) + " has " +
                                           std::to_string(elements) + " elements for " +
                                           std::to_string(channel.times.size()) + " key times (" +
                                           s.interpolation + " needs " +
                                           std::to_string(perKey * channel.times.size()) + ")");
      }
      out.channels_.push_back(std::move(channel));
    }
  }
  if (ignored > 0) {
    warnings.push_back(file + ": ignoring " + std::to_string(ignored) +
                       " animation channel(s) of morph target weights");
  }
  return out;
}

bool GltfAnimation::animates(int node) const {
  return std::any_of(channels_.begin(), channels_.end(), [&](const Channel& c) { return c.node == node; });
}

glm::dvec4 GltfAnimation::sample(const Channel& c, double t) {
  const size_t width = c.path == Path::Rotation ? 4 : 3;
  const bool cubic = c.interpolation == Interpolation::CubicSpline;
  // Element e of key k: CUBICSPLINE stores (in-tangent, value, out-tangent) per key.
  auto element = [&](size_t k, size_t part) {
    const size_t e = cubic ? 3 * k + part : k;
    glm::dvec4 v(0.0);
    for (size_t i = 0; i < width; ++i) v[static_cast<glm::length_t>(i)] = c.values[e * width + i];
    return v;
  };
  const size_t valuePart = cubic ? 1 : 0;
  const size_t n = c.times.size();
  if (t <= c.times.front()) return element(0, valuePart);
  if (t >= c.times.back()) return element(n - 1, valuePart);
  const size_t k = static_cast<size_t>(std::upper_bound(c.times.begin(), c.times.end(), t) -
                                       c.times.begin()) - 1;
  const double t0 = c.times[k], td = double(c.times[k + 1]) - t0;
  const double s = (t - t0) / td;
  if (c.interpolation == Interpolation::Step) return element(k, 0);
  if (c.interpolation == Interpolation::Linear) {
    if (c.path != Path::Rotation) return glm::mix(element(k, 0), element(k + 1, 0), s);
    glm::dquat a = quatOf(element(k, 0)), b = quatOf(element(k + 1, 0));
    if (glm::dot(a, b) < 0.0) b = -b;  // the shorter arc
    const glm::dquat q = glm::normalize(glm::slerp(a, b, s));
    return glm::dvec4(q.x, q.y, q.z, q.w);
  }
  // Cubic Hermite spline (spec Appendix C): tangents are scaled by the key interval.
  const double s2 = s * s, s3 = s2 * s;
  glm::dvec4 v = (2 * s3 - 3 * s2 + 1) * element(k, 1) + td * (s3 - 2 * s2 + s) * element(k, 2) +
                 (-2 * s3 + 3 * s2) * element(k + 1, 1) + td * (s3 - s2) * element(k + 1, 0);
  if (c.path == Path::Rotation) v /= std::max(glm::length(v), 1e-300);
  return v;
}

TrsTransform GltfAnimation::localAt(const tinygltf::Node& node, int nodeIndex, double t) const {
  TrsTransform trs;
  if (node.translation.size() == 3) trs.translation = glm::make_vec3(node.translation.data());
  if (node.scale.size() == 3) trs.scale = glm::make_vec3(node.scale.data());
  if (node.rotation.size() == 4) trs.rotation = quatOf(glm::make_vec4(node.rotation.data()));
  for (const Channel& c : channels_) {
    if (c.node != nodeIndex) continue;
    const glm::dvec4 v = sample(c, t);
    if (c.path == Path::Translation) trs.translation = glm::dvec3(v);
    else if (c.path == Path::Scale) trs.scale = glm::dvec3(v);
    else trs.rotation = quatOf(v);
  }
  return trs;
}

uint32_t GltfAnimation::segmentsFor(double open, double close) const {
  if (!(close > open)) return 0;
  uint32_t segments = 0;
  for (const Channel& c : channels_) {
    bool changes = false;
    double swept = 0.0;
    glm::dvec4 previous = sample(c, open);
    for (uint32_t i = 1; i <= kSweepSteps; ++i) {
      const glm::dvec4 v = sample(c, open + (close - open) * i / kSweepSteps);
      changes = changes || v != previous;
      if (c.path == Path::Rotation) swept += rotationAngle(quatOf(previous), quatOf(v));
      previous = v;
    }
    if (!changes) continue;
    // Key intervals that meet (open, close): their kinks are where linear segments bend.
    const auto first = std::upper_bound(c.times.begin(), c.times.end(), open);
    const auto last = std::lower_bound(c.times.begin(), c.times.end(), close);
    const uint32_t intervals = static_cast<uint32_t>(std::max<std::ptrdiff_t>(last - first, 0)) + 1;
    const uint32_t need = c.path == Path::Rotation ? std::max(segmentsForRotation(swept), intervals) : intervals;
    segments = std::max(segments, std::min(need, gpu::MOTION_MAX_SEGMENTS));
  }
  return segments;
}

}  // namespace curtain
