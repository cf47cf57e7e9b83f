#include "support/test_support.h"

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

std::filesystem::path outputDir(const std::string& testName) {
  std::filesystem::path dir = std::filesystem::current_path() / "test-output" / testName;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace curtain::test
