// Command-line helpers shared by the tools/ programs: a checked number (core/parse_number.h) or
// the program's exit with the parser's message, "TOOL: OPTION: expected ..., got 'TEXT'".
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace curtain::tools {

// The value, or prints "tool: <the error>" to stderr and exits with status 2 (a usage error).
template <typename T>
T valueOrExit(const char* tool, Result<T> parsed) {
  if (!parsed.ok()) {
    std::fprintf(stderr, "%s: %s\n", tool, parsed.error().message.c_str());
    std::exit(2);
  }
  return std::move(parsed).value();
}

// argv[i + 1], the value of option argv[i]; exits with a usage error when it is missing.
inline std::string optionValue(const char* tool, int argc, char** argv, int& i) {
  if (i + 1 >= argc) {
    std::fprintf(stderr, "%s: %s needs a value\n", tool, argv[i]);
    std::exit(2);
  }
  return argv[++i];
}

}  // namespace curtain::tools
