// Every input kept under tests/fuzz/regressions/<target>/ (the crashes of issue 18 and each fuzz
// finding since) fed to the loaders exactly as its fuzz target feeds them (tests/fuzz/
// fuzz_feed.h): each must come back as a Result, loaded or refused. A crash, hang or exception
// here is the finding come back.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "fuzz/fuzz_feed.h"
#include "support/test_support.h"

namespace curtain {
namespace {

using fuzz::Target;

class FuzzRegressions : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzRegressions, EveryKeptInputLoadsOrIsRefused) {
  const std::filesystem::path folder =
      test::sourceDir() / "tests/fuzz/regressions" / fuzz::targetName(GetParam());
  std::vector<std::filesystem::path> inputs;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (entry.is_regular_file()) inputs.push_back(entry.path());
  }
  std::sort(inputs.begin(), inputs.end());
  fuzz::limitHostMemory();
  size_t accepted = 0;
  for (const std::filesystem::path& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    SCOPED_TRACE(input.string());
    accepted += fuzz::feed(GetParam(), bytes.data(), bytes.size());
  }
  unsetenv("CURTAIN_HOST_MEMORY_MB");
  std::printf("%s: %zu inputs replayed, %zu accepted, %zu refused\n", fuzz::targetName(GetParam()),
              inputs.size(), accepted, inputs.size() - accepted);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegressions,
                         ::testing::Values(Target::Gltf, Target::Json, Target::Nff, Target::Obj,
                                           Target::Heightfield, Target::Image),
                         [](const ::testing::TestParamInfo<Target>& info) {
                           return std::string(fuzz::targetName(info.param));
                         });

}  // namespace
}  // namespace curtain
