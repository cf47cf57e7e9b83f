// Checked parsing of numbers given on a command line: the whole text must be the number, within the
// range given; otherwise an Error naming the option and the text ("--spp: expected a whole number
// (between 1 and 65536), got '12x'"). Used by `curtain` (app/cli_args) and the tools/ programs.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "core/error.h"

namespace curtain {

// Decimal digits only (no sign, no blank), in [min, max].
Result<uint32_t> parseUnsigned(const std::string& option, const std::string& text, uint32_t min,
                               uint32_t max);
// A finite number in [min, max] ("0.5", "1e-3"; strtod's syntax, nothing after it).
Result<double> parseFiniteNumber(const std::string& option, const std::string& text, double min,
                                 double max);
// A finite number > 0.
Result<double> parsePositiveNumber(const std::string& option, const std::string& text);
// "640x480" -> (640, 480), each below 2^30; the caller checks the range it needs.
Result<std::pair<uint32_t, uint32_t>> parseSize(const std::string& option, const std::string& text);

}  // namespace curtain
