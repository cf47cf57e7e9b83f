#include "window/window_test_support.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <stb_image.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "support/test_support.h"

namespace curtain::test {

namespace {

class Xvfb {
 public:
  Xvfb() {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      close(fds[0]);
      std::string fd = std::to_string(fds[1]);
      std::freopen("/dev/null", "w", stdout);
      std::freopen("/dev/null", "w", stderr);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1024x768x24", "-nolisten", "tcp",
             static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    if (pid_ < 0) {
      close(fds[0]);
      return;
    }
    // Xvfb writes the display number once it accepts connections.
    std::string number;
    char c;
    while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;
    close(fds[0]);
    if (!number.empty()) display_ = ":" + number;
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

std::filesystem::path runtimeDir() {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("curtain-xdg-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
  return dir;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string xvfbDisplay() {
  static Xvfb server;
  if (server.display().empty()) ADD_FAILURE() << "could not start Xvfb (apt-get install xvfb)";
  return server.display();
}

RunResult runCurtainIn(const std::filesystem::path& dir, const std::string& args, bool withDisplay) {
  std::string env = withDisplay ? "env -u WAYLAND_DISPLAY DISPLAY=" + xvfbDisplay()
                                : std::string("env -u DISPLAY -u WAYLAND_DISPLAY");
  const char* xdg = std::getenv("XDG_RUNTIME_DIR");
  if (!xdg || !*xdg) env += " XDG_RUNTIME_DIR=" + quote(runtimeDir().string());
  std::string cmd = "cd " + quote(dir.string()) + " && " + env + " " + quote(curtainBinary().string()) + " " +
                    args + " 2>&1";
  return runShellCommand(cmd);
}

Rgba8 readPng8(const std::filesystem::path& path) {
  Rgba8 img;
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) return img;
  img.width = uint32_t(w);
  img.height = uint32_t(h);
  img.pixels.assign(data, data + size_t(w) * h * 4);
  stbi_image_free(data);
  return img;
}

ImageDiff compareImages(const Rgba8& a, const Rgba8& b, double thresholdLevels) {
  const size_t pixels = size_t(a.width) * a.height;
  if (a.width != b.width || a.height != b.height || pixels == 0) {
    ADD_FAILURE() << "image sizes differ: " << a.width << "x" << a.height << " vs " << b.width
                  << "x" << b.height;
    return {};
  }
  auto levels = [pixels](const Rgba8& image) {
    std::vector<glm::dvec3> out(pixels);
    for (size_t i = 0; i < pixels; ++i) {
      out[i] = glm::dvec3(image.pixels[4 * i], image.pixels[4 * i + 1], image.pixels[4 * i + 2]);
    }
    return out;
  };
  return compareImages(levels(a), levels(b), thresholdLevels);
}

void writeText(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace curtain::test
