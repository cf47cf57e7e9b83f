// Input events of the preview window, independent of the window system: GLFW callbacks and the
// `--script` player both call these same functions, so a scripted test exercises the code path a
// user's mouse and keyboard do. Camera gestures go to the CameraController; everything else
// becomes an action the frame loop collects once per frame.
#pragma once

#include <cstdint>
#include <string>

#include "camera_controller.h"

namespace curtain {

enum class Key { Unknown, W, A, S, D, Q, E, Home, P, Space, Plus, Minus, F1, Escape };
enum class MouseButton { Left, Middle, Right };

// "W", "Home", "Space", "Plus", "+", "F1", "Escape"/"Esc", ... (case-insensitive); Unknown if none.
Key keyFromName(const std::string& name);
const char* keyName(Key key);

// What happened since the frame loop last asked (one frame's worth of key presses).
struct WindowActions {
  bool save = false;         // P: write PNG + EXR of the accumulation
  bool togglePause = false;  // Space
  bool showHelp = false;     // F1
  bool quit = false;         // Esc
  int depthChange = 0;       // +1 per '+', -1 per '-'
};

// The key list F1 prints.
std::string keyHelpText();

class WindowInput {
 public:
  explicit WindowInput(CameraController& camera) : camera_(camera) {}

  void setViewport(uint32_t width, uint32_t height);
  // Window coordinates in pixels, y down. `shift` turns a left drag into a pan.
  void mouseButton(MouseButton button, bool pressed, bool shift);
  void cursor(double x, double y);
  void scroll(double steps);
  // Key presses and releases; auto-repeat events are ignored (held keys are tracked instead).
  void key(Key key, bool pressed);
  // Applies held fly keys (WASD, Q down, E up) for `seconds` of motion.
  void advance(float seconds);
  bool flying() const;

  WindowActions takeActions();

 private:
  enum class Drag { None, Orbit, Pan };
  CameraController& camera_;
  uint32_t viewportHeight_ = 1;
  Drag drag_ = Drag::None;
  double lastX_ = 0.0, lastY_ = 0.0;
  bool held_[6] = {};  // W A S D Q E
  WindowActions actions_;
};

}  // namespace curtain
