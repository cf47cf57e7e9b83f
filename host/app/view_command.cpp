#include "app/view_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/command_common.h"
#include "render/camera_controller.h"
#include "render/renderer.h"
#include "render/window_glfw.h"
#include "render/window_input.h"
#include "render/window_presenter.h"
#include "render/window_script.h"
#include "vk/context.h"

namespace curtain {
namespace {

using Clock = std::chrono::steady_clock;

// One frame's trace dispatch is sized to about this long, so input is handled at ~20 Hz; a
// single sample per pixel is the floor (on lavapipe at 800x600 one sample already takes longer).
constexpr double kTargetFrameSeconds = 0.05;
constexpr uint32_t kMaxSamplesPerFrame = 256;
// Scripted runs move by a fixed time step per frame, so a replay gives the same camera each time.
constexpr float kScriptedFrameSeconds = 1.0f / 30.0f;
// The half-buffer error estimate reads both accumulators back: refresh it at most this often.
constexpr double kErrorRefreshSeconds = 0.5;

class ViewSession : public ScriptHost {
 public:
  ViewSession(const CliOptions& o, Scene scene) : o_(o), scene_(std::move(scene)), camera_(scene_.camera), input_(camera_) {}

  Status open();
  Status run();
  // Frees the GPU objects (the context stays, so messages about their destruction are counted)
  // and returns the number of validation messages of the whole run.
  uint64_t shutDown() {
    renderer_.reset();
    presenter_.reset();
    return ctx_ ? ctx_->validationMessageCount() : 0;
  }

  void resizeWindow(uint32_t width, uint32_t height) override { window_->requestSize(width, height); }
  void saveScreenshot(const std::string& path) override;

 private:
  Status handleResize();
  Status handleActions(const WindowActions& a);
  Status recreateRenderer(uint32_t maxDepth);
  void saveAccumulation();
  void updateHud(double frameSeconds, uint64_t frameRays);
  void refreshTitle();
  std::string sceneStem() const;

  const CliOptions& o_;
  Scene scene_;
  CameraController camera_;
  WindowInput input_;
  RenderOptions ro_;
  std::unique_ptr<GlfwWindow> window_;  // destroyed after the context, which owns its surface
  std::unique_ptr<vk::Context> ctx_;
  std::unique_ptr<WindowPresenter> presenter_;
  std::unique_ptr<Renderer> renderer_;
  std::optional<ScriptPlayer> script_;
  std::optional<Error> deferredError_;  // a failed screenshot or save: reported at exit
  uint64_t appliedCameraVersion_ = 0;
  bool paused_ = false, quit_ = false;
  uint32_t samplesPerFrame_ = 1;
  uint64_t frames_ = 0;
  double msPerFrame_ = 0.0, mrays_ = 0.0, relMse_ = -1.0;
  Clock::time_point lastErrorUpdate_{};
  double sumSeconds_ = 0.0;
  uint64_t sumRays_ = 0, sumFrames_ = 0;
  std::string hud_;
};

std::string ViewSession::sceneStem() const {
  return o_.scene ? std::filesystem::path(*o_.scene).stem().string() : std::string("whitted");
}

Status ViewSession::open() {
  Result<RenderOptions> options = renderOptionsFor(o_, scene_);
  if (!options.ok()) return options.error();
  ro_ = options.value();
  if (o_.script) {
    Result<std::vector<ScriptEvent>> events = loadWindowScript(*o_.script);
    if (!events.ok()) return events.error();
    script_.emplace(std::move(events.value()));
  }
  Result<std::unique_ptr<GlfwWindow>> w = GlfwWindow::open(ro_.width, ro_.height, "curtain view", input_);
  if (!w.ok()) return w.error();
  window_ = std::move(w.value());

  vk::ContextOptions co = deviceOptions(o_);
  co.instanceExtensions = GlfwWindow::requiredInstanceExtensions();
  co.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  co.createSurface = [this](VkInstance instance) { return window_->createSurface(instance); };
  Result<std::unique_ptr<vk::Context>> ctx = vk::Context::create(co);
  if (!ctx.ok()) return ctx.error();
  ctx_ = std::move(ctx.value());
  if (!o_.quiet) std::fprintf(stderr, "curtain: device %s\n", ctx_->deviceName().c_str());

  Result<std::unique_ptr<WindowPresenter>> p = WindowPresenter::create(*ctx_, window_->framebufferSize());
  if (!p.ok()) return p.error();
  presenter_ = std::move(p.value());
  // The surface decides the final size (a window manager may not grant the one asked for).
  ro_.width = presenter_->extent().width;
  ro_.height = presenter_->extent().height;
  Result<std::unique_ptr<Renderer>> r = Renderer::create(*ctx_, scene_, ro_);
  if (!r.ok()) return r.error();
  renderer_ = std::move(r.value());
  appliedCameraVersion_ = camera_.version();
  samplesPerFrame_ = o_.sppPerFrame.value_or(1);
  if (!o_.quiet) {
    const vk::Swapchain& sc = presenter_->swapchain();
    std::fprintf(stderr, "curtain: window %ux%u, %s, %s present mode\n", ro_.width, ro_.height,
                 sc.bgra() ? "B8G8R8A8_UNORM" : "R8G8B8A8_UNORM",
                 sc.presentMode() == VK_PRESENT_MODE_MAILBOX_KHR     ? "mailbox"
                 : sc.presentMode() == VK_PRESENT_MODE_IMMEDIATE_KHR ? "immediate"
                                                                     : "FIFO");
  }
  if (!o_.quiet && !script_ && !o_.frames) std::fprintf(stderr, "%s", keyHelpText().c_str());
  return {};
}

Status ViewSession::recreateRenderer(uint32_t maxDepth) {
  Scene s = scene_;
  s.camera = camera_.camera();
  RenderOptions ro = ro_;
  ro.maxDepth = maxDepth;
  ro.width = presenter_->extent().width;
  ro.height = presenter_->extent().height;
  renderer_.reset();  // frees its buffers first: two full-size renderers may not fit
  Result<std::unique_ptr<Renderer>> r = Renderer::create(*ctx_, s, ro);
  if (!r.ok()) return r.error();
  renderer_ = std::move(r.value());
  ro_ = ro;
  appliedCameraVersion_ = camera_.version();
  return {};
}

Status ViewSession::handleResize() {
  VkExtent2D fb = window_->framebufferSize();
  while (fb.width == 0 || fb.height == 0) {  // minimised: nothing to show until restored
    window_->waitEvents(0.1);
    if (window_->shouldClose()) return {};
    fb = window_->framebufferSize();
  }
  const VkExtent2D now = presenter_->extent();
  if (!window_->takeResized() && !presenter_->needsResize() && fb.width == now.width && fb.height == now.height) {
    return {};
  }
  CURTAIN_TRY(presenter_->resize(fb));
  CURTAIN_TRY(renderer_->resize(presenter_->extent().width, presenter_->extent().height));
  ro_.width = presenter_->extent().width;
  ro_.height = presenter_->extent().height;
  return {};
}

void ViewSession::saveAccumulation() {
  const std::string base = sceneStem() + "_" + std::to_string(renderer_->samplesDone()) + "spp";
  Status png = writePng(base + ".png", ro_.width, ro_.height, renderer_->srgbImage());
  Status exr = png.ok() ? writeImage(base + ".exr", renderer_->linearImage()) : png;
  if (!exr.ok()) {
    std::fprintf(stderr, "curtain: error: %s\n", exr.error().message.c_str());
    deferredError_ = exr.error();
    return;
  }
  std::fprintf(stderr, "curtain: saved %s.png and %s.exr (%u spp)\n", base.c_str(), base.c_str(),
               renderer_->samplesDone());
}

void ViewSession::saveScreenshot(const std::string& path) {
  if (presenter_->lastImage().empty()) {
    deferredError_ = makeError(path, "no frame has been presented yet");
    return;
  }
  VkExtent2D e = presenter_->lastImageExtent();
  if (Status st = writePng(path, e.width, e.height, presenter_->lastImage()); !st.ok()) deferredError_ = st.error();
}

Status ViewSession::handleActions(const WindowActions& a) {
  if (a.quit) quit_ = true;
  if (a.showHelp) std::printf("%s", keyHelpText().c_str());
  if (a.togglePause) paused_ = !paused_;
  if (a.save) saveAccumulation();
  if (a.depthChange != 0) {
    int depth = std::clamp(int(ro_.maxDepth) + a.depthChange, 1, int(gpu::MAX_RAY_DEPTH_LIMIT));
    if (uint32_t(depth) != ro_.maxDepth) {
      CURTAIN_TRY(recreateRenderer(uint32_t(depth)));
      if (!o_.quiet) std::fprintf(stderr, "curtain: max depth %d\n", depth);
    }
  }
  return {};
}

void ViewSession::updateHud(double frameSeconds, uint64_t frameRays) {
  // Exponential smoothing over ~10 frames keeps the numbers readable while they change.
  const double ms = frameSeconds * 1e3, mrays = frameSeconds > 0.0 ? frameRays / frameSeconds * 1e-6 : 0.0;
  msPerFrame_ = msPerFrame_ == 0.0 ? ms : 0.9 * msPerFrame_ + 0.1 * ms;
  mrays_ = mrays_ == 0.0 ? mrays : 0.9 * mrays_ + 0.1 * mrays;
  // Two half-buffers need two samples; a restarted accumulation drops the old estimate at once.
  if (renderer_->samplesDone() < 2) {
    relMse_ = -1.0;
  } else if (relMse_ < 0.0 ||
             Clock::now() - lastErrorUpdate_ > std::chrono::duration<double>(kErrorRefreshSeconds)) {
    relMse_ = renderer_->estimateError().relMse;
    lastErrorUpdate_ = Clock::now();
  }
  refreshTitle();
}


void ViewSession::refreshTitle() {
  char buf[256];
  char err[32] = "n/a";
  if (relMse_ >= 0.0) std::snprintf(err, sizeof(err), "%.2e", relMse_);
  std::snprintf(buf, sizeof(buf), "curtain view: %s | %u spp | %.1f ms/frame | %.2f Mrays/s | relMSE %s | depth %u%s | F1 keys",
                sceneStem().c_str(), renderer_->samplesDone(), msPerFrame_, mrays_, err, ro_.maxDepth,
                paused_ ? " | paused" : "");
  hud_ = buf;
  window_->setTitle(hud_);
}

Status ViewSession::run() {
  const bool scripted = script_.has_value() || o_.frames.has_value();
  const bool capture = script_.has_value() || o_.screenshot.has_value();
  Clock::time_point last = Clock::now();
  double lastFrameSeconds = 0.0;
  while (!quit_) {
    window_->poll();
    if (window_->shouldClose()) break;
    const bool more = script_ ? script_->beforeFrame(input_, *this) : true;
    CURTAIN_TRY(handleActions(input_.takeActions()));
    if (quit_ || (!more && !o_.frames) || (o_.frames && frames_ >= *o_.frames)) break;
    // Held fly keys move by the last frame's duration, capped so a stall (a resize, a depth
    // change) does not throw the camera across the scene.
    input_.advance(scripted ? kScriptedFrameSeconds : float(std::min(lastFrameSeconds, 0.25)));
    CURTAIN_TRY(handleResize());
    if (window_->shouldClose()) break;
    if (camera_.version() != appliedCameraVersion_) {
      renderer_->setCamera(camera_.camera());
      appliedCameraVersion_ = camera_.version();
    }
    const bool capped = o_.spp && renderer_->samplesDone() >= *o_.spp;
    const uint64_t raysBefore = renderer_->rayCounts().total();
    if (!paused_ && !capped) {
      uint32_t n = samplesPerFrame_;
      if (o_.spp) n = std::min(n, *o_.spp - renderer_->samplesDone());
      renderer_->addSamples(n);
      if (!o_.sppPerFrame) {
        // Next frame's samples from this one's time per sample, at most doubling per frame.
        double perSample = renderer_->lastDispatchSeconds() / n;
        if (perSample > 0.0) {
          samplesPerFrame_ = uint32_t(std::clamp(kTargetFrameSeconds / perSample, 1.0,
                                                 std::min(2.0 * samplesPerFrame_, double(kMaxSamplesPerFrame))));
        }
      }
    }
    if (presenter_->present(*renderer_, capture) == WindowPresenter::Outcome::OutOfDate) continue;
    ++frames_;
    const Clock::time_point now = Clock::now();
    lastFrameSeconds = std::chrono::duration<double>(now - last).count();
    last = now;
    const uint64_t frameRays = renderer_->rayCounts().total() - raysBefore;
    // The first frame includes start-up; the summary averages the rest.
    if (frames_ > 1 && frameRays > 0) {
      sumSeconds_ += lastFrameSeconds;
      sumRays_ += frameRays;
      ++sumFrames_;
    }
    updateHud(lastFrameSeconds, frameRays);
    if ((paused_ || capped) && !scripted && !input_.flying()) window_->waitEvents(0.1);
  }
  if (o_.screenshot) saveScreenshot(*o_.screenshot);
  if (!o_.quiet) {
    if (frames_ > 0 && renderer_->samplesDone() >= 2) {  // the closing line: a fresh estimate
      relMse_ = renderer_->estimateError().relMse;
      refreshTitle();
    }
    std::fprintf(stderr, "curtain: view: %llu frames, %u spp in the last accumulation",
                 (unsigned long long)frames_, renderer_->samplesDone());
    if (sumFrames_ > 0) {
      std::fprintf(stderr, "; %.1f ms/frame and %.2f Mrays/s on average (after the first frame)",
                   sumSeconds_ / sumFrames_ * 1e3, sumRays_ / sumSeconds_ * 1e-6);
    }
    std::fprintf(stderr, "\ncurtain: last heads-up: %s\n", hud_.c_str());
  }
  if (deferredError_) return *deferredError_;
  return {};
}

}  // namespace

int runView(const CliOptions& o) {
  Result<Scene> loaded = loadCommandScene(o);
  if (!loaded.ok()) return fail(loaded.error());
  uint64_t messages = 0;
  Status status;
  {
    ViewSession session(o, std::move(loaded.value()));
    status = session.open();
    if (status.ok()) status = session.run();
    messages = session.shutDown();
  }
  if (!status.ok()) return fail(status.error());
  return validationStatus(messages);
}

}  // namespace curtain
