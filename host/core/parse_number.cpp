#include "core/parse_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace curtain {

Result<uint32_t> parseUnsigned(const std::string& option, const std::string& text, uint32_t min,
                               uint32_t max) {
  const std::string range = " (between " + std::to_string(min) + " and " + std::to_string(max) + ")";
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    return Error{option + ": expected a whole number" + range + ", got '" + text + "'"};
  }
  errno = 0;
  unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < min || v > max) {
    return Error{option + ": " + text + " is out of range" + range};
  }
  return uint32_t(v);
}

Result<double> parsePositiveNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !(v > 0.0) ||
      !std::isfinite(v)) {
    return Error{option + ": expected a positive number, got '" + text + "'"};
  }
  return v;
}

Result<double> parseFiniteNumber(const std::string& option, const std::string& text, double min,
                                 double max) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v) ||
      v < min || v > max) {
    return Error{option + ": expected a number between " + std::to_string(min) + " and " +
                 std::to_string(max) + ", got '" + text + "'"};
  }
  return v;
}

Result<std::pair<uint32_t, uint32_t>> parseSize(const std::string& option, const std::string& text) {
  size_t x = text.find('x');
  if (x == std::string::npos) return Error{option + ": expected WIDTHxHEIGHT, got '" + text + "'"};
  // The image-size limits are checked by the renderer; here only the syntax and 32-bit range.
  Result<uint32_t> w = parseUnsigned(option + " width", text.substr(0, x), 0, 1u << 30);
  if (!w.ok()) return w.error();
  Result<uint32_t> h = parseUnsigned(option + " height", text.substr(x + 1), 0, 1u << 30);
  if (!h.ok()) return h.error();
  return std::make_pair(w.value(), h.value());
}

}  // namespace curtain
