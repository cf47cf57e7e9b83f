#include "partial_image.h"

#include <tinyexr.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>

#include "parse_number.h"

namespace curtain {

namespace {

// Channel c of the file: component `component` of one of AccumulationSums' planes.
// Alphabetical order.
enum class Plane { All, Odd, Compensation };
struct ChannelSpec {
  const char* name;
  Plane plane;
  int component;
};
constexpr std::array<ChannelSpec, 11> kChannels = {{{"comp.B", Plane::Compensation, 2},
                                                    {"comp.G", Plane::Compensation, 1},
                                                    {"comp.R", Plane::Compensation, 0},
                                                    {"odd.B", Plane::Odd, 2},
                                                    {"odd.G", Plane::Odd, 1},
                                                    {"odd.R", Plane::Odd, 0},
                                                    {"odd.count", Plane::Odd, 3},
                                                    {"sum.B", Plane::All, 2},
                                                    {"sum.G", Plane::All, 1},
                                                    {"sum.R", Plane::All, 0},
                                                    {"sum.count", Plane::All, 3}}};

// Component `component` of pixel i of a plane, for reading (an empty compensation is zero) and
// for filling one that was sized.
float& planeValue(AccumulationSums& s, Plane plane, int component, size_t i) {
  switch (plane) {
    case Plane::Odd: return s.odd[i][component];
    case Plane::Compensation: return s.compensation[i][component];
    case Plane::All: break;
  }
  return s.all[i][component];
}
float planeValue(const AccumulationSums& s, Plane plane, int component, size_t i) {
  if (plane == Plane::Compensation && s.compensation.empty()) return 0.0f;
  return planeValue(const_cast<AccumulationSums&>(s), plane, component, i);
}

// The largest partial read: the renderer's own image limits (render/renderer.cpp).
constexpr int kMaxSide = 16384;
constexpr uint64_t kMaxPixels = 1ull << 28;

std::string takeError(const char* err) {
  std::string why = err ? err : "unknown tinyexr error";
  if (err) FreeEXRErrorMessage(err);
  return why;
}

std::vector<std::pair<std::string, std::string>> attributesOf(const PartialInfo& i) {
  return {{kPartialFormatAttribute, kPartialFormatVersion},
          {"curtain.sceneHash", i.sceneHash},
          {"curtain.options", i.options},
          {"curtain.sampleFirst", std::to_string(i.first)},
          {"curtain.sampleEnd", std::to_string(i.end)},
          {"curtain.sampleTotal", std::to_string(i.total)},
          {"curtain.version", i.version},
          {"curtain.commit", i.commit},
          {"curtain.scene", i.scene},
          {"curtain.device", i.device}};
}

// Frees what tinyexr allocated for a parsed header and a loaded image, on every path.
struct ExrHandles {
  EXRHeader header;
  EXRImage image;
  bool headerParsed = false, imageLoaded = false;
  ExrHandles() {
    InitEXRHeader(&header);
    InitEXRImage(&image);
  }
  ~ExrHandles() {
    if (imageLoaded) FreeEXRImage(&image);
    if (headerParsed) FreeEXRHeader(&header);
  }
};

Result<uint32_t> sampleNumber(const std::string& file, const std::map<std::string, std::string>& a,
                              const std::string& key) {
  auto it = a.find(key);
  if (it == a.end()) return makeError(file, "not a Curtain partial: no " + key + " attribute");
  Result<uint32_t> n = parseUnsigned(key, it->second, 0, 0xFFFFFFFFu);
  if (!n.ok()) return makeError(file, n.error().message);
  return n.value();
}

// The first key=value pair in which two option lists differ, as "key=a vs key=b".
std::string firstDifference(const std::string& a, const std::string& b) {
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    for (size_t start = 0; start < s.size();) {
      size_t space = std::min(s.find(' ', start), s.size());
      out.push_back(s.substr(start, space - start));
      start = space + 1;
    }
    return out;
  };
  std::vector<std::string> x = split(a), y = split(b);
  for (size_t i = 0; i < std::max(x.size(), y.size()); ++i) {
    std::string u = i < x.size() ? x[i] : "(none)", v = i < y.size() ? y[i] : "(none)";
    if (u != v) return u + " vs " + v;
  }
  return "(identical)";
}

}  // namespace

Status writePartialExr(const std::filesystem::path& path, const PartialImage& p) {
  const AccumulationSums& s = p.sums;
  const size_t pixels = size_t(s.width) * s.height;
  CURTAIN_CHECK(s.all.size() == pixels && s.odd.size() == pixels);
  CURTAIN_CHECK(s.compensation.empty() || s.compensation.size() == pixels);
  std::vector<std::vector<float>> planes(kChannels.size(), std::vector<float>(pixels));
  std::vector<unsigned char*> planePointers;
  for (size_t c = 0; c < kChannels.size(); ++c) {
    for (size_t i = 0; i < pixels; ++i) {
      planes[c][i] = planeValue(s, kChannels[c].plane, kChannels[c].component, i);
    }
    planePointers.push_back(reinterpret_cast<unsigned char*>(planes[c].data()));
  }
  EXRImage image;
  InitEXRImage(&image);
  image.num_channels = int(kChannels.size());
  image.images = planePointers.data();
  image.width = int(s.width);
  image.height = int(s.height);

  EXRHeader header;
  InitEXRHeader(&header);
  std::vector<EXRChannelInfo> channels(kChannels.size());
  std::vector<int> pixelTypes(kChannels.size(), TINYEXR_PIXELTYPE_FLOAT);
  for (size_t c = 0; c < kChannels.size(); ++c) {
    std::memset(&channels[c], 0, sizeof(EXRChannelInfo));
    std::strncpy(channels[c].name, kChannels[c].name, sizeof(channels[c].name) - 1);
  }
  header.num_channels = int(kChannels.size());
  header.channels = channels.data();
  header.pixel_types = pixelTypes.data();
  header.requested_pixel_types = pixelTypes.data();
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;  // lossless: the sums' bits survive
  std::vector<std::pair<std::string, std::string>> text = attributesOf(p.info);
  std::vector<EXRAttribute> attributes(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    std::memset(&attributes[i], 0, sizeof(EXRAttribute));
    std::strncpy(attributes[i].name, text[i].first.c_str(), sizeof(attributes[i].name) - 1);
    std::strncpy(attributes[i].type, "string", sizeof(attributes[i].type) - 1);
    // OpenEXR's string attribute: the bytes without a terminator. tinyexr copies them.
    attributes[i].value = reinterpret_cast<unsigned char*>(text[i].second.data());
    attributes[i].size = int(text[i].second.size());
  }
  header.num_custom_attributes = int(attributes.size());
  header.custom_attributes = attributes.data();
  const char* err = nullptr;
  if (SaveEXRImageToFile(&image, &header, path.c_str(), &err) != TINYEXR_SUCCESS) {
    return makeError(path.string(), "cannot write partial EXR: " + takeError(err));
  }
  return {};
}

namespace {

// The header checks and, unless headerOnly, the sums.
Result<PartialImage> readPartial(const std::filesystem::path& path, bool headerOnly) {
  const std::string file = path.string();
  EXRVersion version;
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS) {
    return makeError(file, "cannot read partial: not an OpenEXR file (or missing)");
  }
  if (version.multipart || version.non_image || version.tiled) {
    return makeError(file, "not a Curtain partial: a tiled, deep or multi-part EXR");
  }
  ExrHandles h;
  const char* err = nullptr;
  if (ParseEXRHeaderFromFile(&h.header, &version, path.c_str(), &err) != TINYEXR_SUCCESS) {
    return makeError(file, "cannot read partial EXR header: " + takeError(err));
  }
  h.headerParsed = true;
  std::map<std::string, std::string> attrs;
  for (int i = 0; i < h.header.num_custom_attributes; ++i) {
    const EXRAttribute& a = h.header.custom_attributes[i];
    if (std::strcmp(a.type, "string") != 0 || a.size < 0) continue;
    attrs[a.name] = std::string(reinterpret_cast<const char*>(a.value), size_t(a.size));
  }
  auto format = attrs.find(kPartialFormatAttribute);
  if (format == attrs.end()) {
    return makeError(file,
                     "not a Curtain partial (no curtain.partial attribute; an image from "
                     "`curtain render --exr` is not a partial, use --partial)");
  }
  if (format->second != kPartialFormatVersion) {
    return makeError(file, "Curtain partial format '" + format->second +
                               "' is not supported (this "
                               "curtain reads format " +
                               kPartialFormatVersion + ")");
  }
  const int w = h.header.data_window.max_x - h.header.data_window.min_x + 1;
  const int ht = h.header.data_window.max_y - h.header.data_window.min_y + 1;
  if (w < 1 || ht < 1 || w > kMaxSide || ht > kMaxSide || uint64_t(w) * uint64_t(ht) > kMaxPixels) {
    return makeError(
        file, "partial size " + std::to_string(w) + "x" + std::to_string(ht) + " is out of range");
  }
  std::array<int, kChannels.size()> index;
  index.fill(-1);
  for (int c = 0; c < h.header.num_channels; ++c) {
    for (size_t k = 0; k < kChannels.size(); ++k) {
      if (std::strcmp(h.header.channels[c].name, kChannels[k].name) == 0) index[k] = c;
    }
    if (h.header.pixel_types[c] != TINYEXR_PIXELTYPE_FLOAT) {
      return makeError(file, std::string("channel ") + h.header.channels[c].name +
                                 " is not 32-bit float (a partial's sums must be)");
    }
    h.header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
  }
  for (size_t k = 0; k < kChannels.size(); ++k) {
    if (index[k] < 0)
      return makeError(file, std::string("partial has no channel ") + kChannels[k].name);
  }
  PartialImage p;
  p.sums.width = uint32_t(w);
  p.sums.height = uint32_t(ht);
  auto text = [&](const char* key) {
    auto it = attrs.find(key);
    return it == attrs.end() ? std::string() : it->second;
  };
  PartialInfo& info = p.info;
  info.sceneHash = text("curtain.sceneHash");
  info.options = text("curtain.options");
  info.version = text("curtain.version");
  info.commit = text("curtain.commit");
  info.scene = text("curtain.scene");
  info.device = text("curtain.device");
  if (info.sceneHash.empty() || info.options.empty()) {
    return makeError(file, "not a Curtain partial: no curtain.sceneHash or curtain.options");
  }
  Result<uint32_t> first = sampleNumber(file, attrs, "curtain.sampleFirst");
  if (!first.ok()) return first.error();
  Result<uint32_t> end = sampleNumber(file, attrs, "curtain.sampleEnd");
  if (!end.ok()) return end.error();
  Result<uint32_t> total = sampleNumber(file, attrs, "curtain.sampleTotal");
  if (!total.ok()) return total.error();
  info.first = first.value();
  info.end = end.value();
  info.total = total.value();
  if (info.first >= info.end || info.end > info.total) {
    return makeError(file, "partial's sample range [" + std::to_string(info.first) + ", " +
                               std::to_string(info.end) + ") of " + std::to_string(info.total) +
                               " samples is not a range inside the sequence");
  }
  if (headerOnly) return p;
  if (LoadEXRImageFromFile(&h.image, &h.header, path.c_str(), &err) != TINYEXR_SUCCESS) {
    return makeError(file, "cannot read partial EXR: " + takeError(err));
  }
  h.imageLoaded = true;
  if (h.image.width != w || h.image.height != ht || !h.image.images) {
    return makeError(file, "partial image data does not match its header");
  }
  const size_t pixels = size_t(w) * size_t(ht);
  p.sums.all.assign(pixels, glm::vec4(0.0f));
  p.sums.odd.assign(pixels, glm::vec4(0.0f));
  p.sums.compensation.assign(pixels, glm::vec3(0.0f));
  for (size_t k = 0; k < kChannels.size(); ++k) {
    const float* src = reinterpret_cast<const float*>(h.image.images[index[k]]);
    for (size_t i = 0; i < pixels; ++i) {
      planeValue(p.sums, kChannels[k].plane, kChannels[k].component, i) = src[i];
    }
  }
  return p;
}

// One step of Kahan's compensated summation, the operations of shaders/trace.comp's in order.
void kahanAdd(float& sum, float& compensation, float x) {
  const volatile float y = x - compensation;
  const volatile float t = sum + y;
  const volatile float lost = t - sum;
  compensation = lost - y;
  sum = t;
}

std::string rangeText(const PartialHeader& p) {
  return p.file + " [" + std::to_string(p.info.first) + ", " + std::to_string(p.info.end) + ")";
}

}  // namespace

Result<PartialImage> readPartialExr(const std::filesystem::path& path) {
  return readPartial(path, false);
}

Result<PartialHeader> readPartialHeader(const std::filesystem::path& path) {
  Result<PartialImage> p = readPartial(path, true);
  if (!p.ok()) return p.error();
  return PartialHeader{path.string(), p->info, p->sums.width, p->sums.height};
}

Result<MergeResult> mergePartialFiles(const std::vector<std::string>& files, bool allowGaps) {
  if (files.empty()) return Error{"merge: no partials given"};
  std::vector<PartialHeader> parts;
  for (const std::string& file : files) {
    Result<PartialHeader> h = readPartialHeader(file);
    if (!h.ok()) return h.error();
    parts.push_back(std::move(h.value()));
  }
  const PartialHeader& ref = parts.front();
  for (const PartialHeader& p : parts) {
    const PartialInfo& a = ref.info;
    const PartialInfo& b = p.info;
    if (b.sceneHash != a.sceneHash) {
      return Error{"merge: " + ref.file + " and " + p.file + " are partials of different scenes (" +
                   a.scene + " hash " + a.sceneHash + ", " + b.scene + " hash " + b.sceneHash +
                   ")"};
    }
    if (b.options != a.options) {
      return Error{"merge: " + ref.file + " and " + p.file +
                   " were rendered with different options (" +
                   firstDifference(a.options, b.options) + ")"};
    }
    if (p.width != ref.width || p.height != ref.height) {
      return Error{"merge: " + ref.file + " and " + p.file + " differ in image size"};
    }
  }
  std::stable_sort(parts.begin(), parts.end(), [](const PartialHeader& x, const PartialHeader& y) {
    return x.info.first < y.info.first;
  });
  const uint32_t total = parts.front().info.total;
  MergeResult m;
  for (size_t k = 0; k < parts.size(); ++k) {
    const PartialInfo& cur = parts[k].info;
    const uint32_t expected = k == 0 ? 0u : parts[k - 1].info.end;
    if (k > 0 && cur.first < expected) {
      return Error{"merge: " + rangeText(parts[k - 1]) + " and " + rangeText(parts[k]) +
                   " overlap (samples " + std::to_string(cur.first) + " to " +
                   std::to_string(std::min(expected, cur.end) - 1) + " are in both)"};
    }
    if (cur.first > expected && !allowGaps) {
      return Error{"merge: samples " + std::to_string(expected) + " to " +
                   std::to_string(cur.first - 1) + " of " + std::to_string(total) +
                   " are in no partial (" +
                   (k == 0 ? "before " + rangeText(parts[k])
                           : "between " + rangeText(parts[k - 1]) + " and " + rangeText(parts[k])) +
                   "); --allow-gaps merges what there is"};
    }
    m.samples += cur.end - cur.first;
  }
  const PartialHeader& last = parts.back();
  if (last.info.end < total && !allowGaps) {
    return Error{"merge: samples " + std::to_string(last.info.end) + " to " +
                 std::to_string(total - 1) + " of " + std::to_string(total) +
                 " are in no partial (after " + rangeText(last) +
                 "); --allow-gaps merges what there is"};
  }
  const PartialHeader& first = parts.front();
  for (const PartialHeader& p : parts) {
    if (p.info.version != first.info.version || p.info.commit != first.info.commit) {
      m.notes.push_back(p.file + " was made by curtain " + p.info.version + " " + p.info.commit +
                        ", " + first.file + " by " + first.info.version + " " + first.info.commit);
    }
    if (p.info.device != first.info.device) {
      m.notes.push_back(p.file + " was rendered on " + p.info.device + ", " + first.file + " on " +
                        first.info.device + ": the merge equals no single run bit for bit");
    }
  }
  // The fold in range order (partial_image.h): the first partial's sums and compensation, then
  // each next partial's rgb sum (and minus its compensation where that is not zero) by Kahan's
  // step as trace.comp takes it, counts and odd sums added in float; one partial in memory at a
  // time. volatile keeps every float operation as written (no fusing or reordering).
  for (size_t k = 0; k < parts.size(); ++k) {
    Result<PartialImage> p = readPartialExr(parts[k].file);
    if (!p.ok()) return p.error();
    if (p->info.sceneHash != parts[k].info.sceneHash || p->info.first != parts[k].info.first ||
        p->info.end != parts[k].info.end) {
      return makeError(parts[k].file, "changed while the merge read it");
    }
    if (k == 0) {
      m.sums = std::move(p->sums);
      continue;
    }
    const AccumulationSums& s = p->sums;
    for (size_t i = 0; i < m.sums.all.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        float& sum = m.sums.all[i][c];
        float& compensation = m.sums.compensation[i][c];
        kahanAdd(sum, compensation, s.all[i][c]);
        if (s.compensation[i][c] != 0.0f) kahanAdd(sum, compensation, -s.compensation[i][c]);
      }
      m.sums.all[i].w += s.all[i].w;
      m.sums.odd[i] += s.odd[i];
    }
  }
  m.info = first.info;
  m.info.end = last.info.end;
  m.parts = std::move(parts);
  return m;
}

std::vector<glm::vec3> meanRadiance(const AccumulationSums& s) {
  std::vector<glm::vec3> out(s.all.size());
  for (size_t i = 0; i < s.all.size(); ++i) {
    out[i] = s.all[i].w > 0.0f ? glm::vec3(s.all[i]) / s.all[i].w : glm::vec3(0.0f);
  }
  return out;
}

}  // namespace curtain
