// The sampling side of the command line: the --filter names, the sample dimensions' names, and
// what `curtain render` reports about the sample tables it made (summary line and --stats).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/sample_points.h"

namespace curtain {

// "box" (FILTER_BOX) or "tent" (FILTER_TENT).
const char* pixelFilterName(uint32_t filter);
// Parses a --filter value; the error names `option` and lists the valid names.
Result<uint32_t> parsePixelFilter(const std::string& option, const std::string& text);
// Parses a --sampler value; the error names `option` and lists the valid names.
Result<sampling::SamplerKind> parseSamplerOption(const std::string& option, const std::string& text);

// "pixel", "lens", "time", "light[b]", "gloss[b]" (b the bounce) for a SAMPLE_DIM_* value.
std::string sampleDimensionName(uint32_t dim);
// The names of `dims`, space-separated.
std::string sampleDimensionList(const std::vector<uint32_t>& dims);
// The dimensions whose tables were made, in SAMPLE_DIM_* order.
std::vector<uint32_t> madeDimensions(const SampleTables& tables);

// "sampling: stratified sampler, box filter; 2 tables of 4096 points, built in 0.001 s
// (pixel light[0])\n".
std::string samplingSummaryText(const SampleTables& tables, uint32_t filter);
// {"sampler", "filter", "tables": {"count", "size", "dimensions", "build_seconds"}}.
nlohmann::json samplingJson(const SampleTables& tables, uint32_t filter);

}  // namespace curtain
