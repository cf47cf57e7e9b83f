// `curtain view --script FILE`: a list of input events replayed through WindowInput (the path GLFW
// callbacks take), one per line, '#' starts a comment:
//   frame N                    render N frames
//   drag BUTTON X0 Y0 X1 Y1    press left|middle|right|shift-left at (X0,Y0), move to (X1,Y1) in
//                              8 steps, release (all before the next frame)
//   key NAME [N]               press and release NAME (W, Home, P, Space, Plus, Minus, F1, Esc...);
//                              with N, hold it down for N frames (fly keys move while held)
//   scroll STEPS               scroll wheel, STEPS > 0 towards the target
//   resize W H                 resize the real window to W x H (the swapchain follows)
//   screenshot FILE            save the image the swapchain last showed (PNG)
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "window_input.h"

namespace curtain {

struct ScriptEvent {
  enum class Kind { Frames, Drag, Key, Scroll, Resize, Screenshot } kind;
  uint32_t count = 0;  // Frames: frames; Key: frames held (0: press and release at once)
  MouseButton button = MouseButton::Left;
  bool shift = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // Drag
  Key key = Key::Unknown;
  double steps = 0.0;                      // Scroll
  uint32_t width = 0, height = 0;          // Resize
  std::string path;                        // Screenshot
  int line = 0;
};

Result<std::vector<ScriptEvent>> parseWindowScript(const std::string& text, const std::string& where);
Result<std::vector<ScriptEvent>> loadWindowScript(const std::filesystem::path& path);

// What the player needs from the window besides WindowInput: the non-input events.
struct ScriptHost {
  virtual ~ScriptHost() = default;
  virtual void resizeWindow(uint32_t width, uint32_t height) = 0;
  virtual void saveScreenshot(const std::string& path) = 0;
};

// Replays events between frames. Before each frame the loop calls beforeFrame(), which applies
// every event up to the next frame boundary.
class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::vector<ScriptEvent> events) : events_(std::move(events)) {}
  // False once the script is exhausted (no more frames asked for); the events are still applied.
  bool beforeFrame(WindowInput& input, ScriptHost& host);

 private:
  std::vector<ScriptEvent> events_;
  size_t next_ = 0;
  uint32_t framesLeft_ = 0;
  Key held_ = Key::Unknown;
};

}  // namespace curtain
