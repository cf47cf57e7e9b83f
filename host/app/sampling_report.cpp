#include "app/sampling_report.h"

#include <cstdio>

namespace curtain {

const char* pixelFilterName(uint32_t filter) { return filter == gpu::FILTER_TENT ? "tent" : "box"; }

Result<uint32_t> parsePixelFilter(const std::string& option, const std::string& text) {
  if (text == "box") return gpu::FILTER_BOX;
  if (text == "tent") return gpu::FILTER_TENT;
  return Error{option + ": unknown pixel filter '" + text + "' (valid: box, tent)"};
}

Result<sampling::SamplerKind> parseSamplerOption(const std::string& option, const std::string& text) {
  Result<sampling::SamplerKind> kind = sampling::parseSamplerKind(text);
  if (kind.ok()) return kind;
  // parseSamplerKind says "sampler: unknown sampler 'x' (valid: ...)"; keep its list, name the option.
  const std::string& m = kind.error().message;
  const size_t colon = m.find(": ");
  return Error{option + (colon == std::string::npos ? ": " + m : m.substr(colon))};
}

std::string sampleDimensionName(uint32_t dim) {
  if (dim == gpu::SAMPLE_DIM_PIXEL) return "pixel";
  if (dim == gpu::SAMPLE_DIM_LENS) return "lens";
  if (dim == gpu::SAMPLE_DIM_TIME) return "time";
  if (dim == gpu::SAMPLE_DIM_WAVELENGTH) return "wavelength";
  if (dim >= gpu::SAMPLE_DIM_LIGHT && dim < gpu::SAMPLE_DIM_LIGHT + gpu::SAMPLE_TABLE_BOUNCES) {
    return "light[" + std::to_string(dim - gpu::SAMPLE_DIM_LIGHT) + "]";
  }
  if (dim >= gpu::SAMPLE_DIM_GLOSS && dim < gpu::SAMPLE_DIM_GLOSS + gpu::SAMPLE_TABLE_BOUNCES) {
    return "gloss[" + std::to_string(dim - gpu::SAMPLE_DIM_GLOSS) + "]";
  }
  return "dimension " + std::to_string(dim);
}

std::string sampleDimensionList(const std::vector<uint32_t>& dims) {
  std::string out;
  for (uint32_t d : dims) {
    if (!out.empty()) out += ' ';
    out += sampleDimensionName(d);
  }
  return out;
}

std::vector<uint32_t> madeDimensions(const SampleTables& tables) {
  std::vector<uint32_t> dims;
  for (uint32_t d = 0; d < gpu::SAMPLE_DIM_COUNT; ++d) {
    if (tables.has(d)) dims.push_back(d);
  }
  return dims;
}

std::string samplingSummaryText(const SampleTables& tables, uint32_t filter) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%u tables of %u points, built in %.3f s", tables.tableCount(),
                tables.tableSize, tables.buildSeconds);
  return "sampling: " + std::string(sampling::samplerKindName(tables.sampler)) + " sampler, " +
         pixelFilterName(filter) + " filter; " + buf + " (" +
         sampleDimensionList(madeDimensions(tables)) + ")\n";
}

nlohmann::json samplingJson(const SampleTables& tables, uint32_t filter) {
  nlohmann::json dims = nlohmann::json::array();
  for (uint32_t d : madeDimensions(tables)) dims.push_back(sampleDimensionName(d));
  return {{"sampler", std::string(sampling::samplerKindName(tables.sampler))},
          {"filter", pixelFilterName(filter)},
          {"tables",
           {{"count", tables.tableCount()},
            {"size", tables.tableSize},
            {"dimensions", dims},
            {"build_seconds", tables.buildSeconds}}}};
}

}  // namespace curtain
