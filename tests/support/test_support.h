// Helpers shared by every test executable: where the shared scenes are, and the skip-or-fail rule
// for tests that need them (design.md §2: skipped locally when absent, a failure in CI).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace curtain::test {

// Absolute path of a file under ../shared/scenes (CURTAIN_SCENES_DIR).
std::filesystem::path sharedScene(const std::string& relative);

// True when the file exists. When it does not: a failure if CURTAIN_REQUIRE_SCENES, else false
// (the caller then GTEST_SKIP()s).
bool haveSharedScene(const std::filesystem::path& path);

// Repository paths and the built binary.
std::filesystem::path sourceDir();
std::filesystem::path curtainBinary();

// Runs a shell command, capturing stdout and stderr together; exitCode is -1 when it did not
// exit normally (a signal: a crash counts as a failure, never as an orderly error).
struct RunResult {
  int exitCode = -1;
  std::string output;
};
RunResult runShellCommand(const std::string& command);
// Runs the built `curtain` binary with these arguments.
RunResult runCurtain(const std::string& args);

// A fresh folder for a test's output files (under the build tree's Testing/ folder).
std::filesystem::path outputDir(const std::string& testName);

}  // namespace curtain::test

#define CURTAIN_REQUIRE_SHARED_SCENE(path)                                    \
  do {                                                                        \
    if (!::curtain::test::haveSharedScene(path)) GTEST_SKIP() << "missing " << (path); \
  } while (0)
