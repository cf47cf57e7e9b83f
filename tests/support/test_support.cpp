#include "support/test_support.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace curtain::test {

std::filesystem::path sharedScene(const std::string& relative) {
  return std::filesystem::path(CURTAIN_SCENES_DIR) / relative;
}

bool haveSharedScene(const std::filesystem::path& path) {
  if (std::filesystem::exists(path)) return true;
  if (CURTAIN_REQUIRE_SCENES) {
    ADD_FAILURE() << "shared scene missing (CURTAIN_REQUIRE_SCENES is on): " << path;
  }
  return false;
}

std::filesystem::path sourceDir() { return CURTAIN_SOURCE_DIR; }
std::filesystem::path curtainBinary() { return CURTAIN_BINARY; }

RunResult runShellCommand(const std::string& command) {
  RunResult r;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  int status = pclose(p);
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  return r;
}

RunResult runCurtain(const std::string& args) {
  return runShellCommand(curtainBinary().string() + " " + args + " 2>&1");
}

std::filesystem::path outputDir(const std::string& testName) {
  std::filesystem::path dir = std::filesystem::current_path() / "test-output" / testName;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace curtain::test
