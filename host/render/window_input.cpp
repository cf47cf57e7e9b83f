#include "window_input.h"

#include <algorithm>
#include <cctype>

namespace curtain {

namespace {
struct KeyNameEntry {
  const char* name;
  Key key;
};
constexpr KeyNameEntry kKeyNames[] = {
    {"w", Key::W},         {"a", Key::A},         {"s", Key::S},        {"d", Key::D},
    {"q", Key::Q},         {"e", Key::E},         {"home", Key::Home},  {"p", Key::P},
    {"space", Key::Space}, {"plus", Key::Plus},   {"+", Key::Plus},     {"minus", Key::Minus},
    {"-", Key::Minus},     {"f1", Key::F1},       {"escape", Key::Escape}, {"esc", Key::Escape}};

int flyIndex(Key k) {
  switch (k) {
    case Key::W: return 0;
    case Key::A: return 1;
    case Key::S: return 2;
    case Key::D: return 3;
    case Key::Q: return 4;
    case Key::E: return 5;
    default: return -1;
  }
}
}  // namespace

Key keyFromName(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const KeyNameEntry& e : kKeyNames) {
    if (n == e.name) return e.key;
  }
  return Key::Unknown;
}

const char* keyName(Key key) {
  for (const KeyNameEntry& e : kKeyNames) {
    if (e.key == key) return e.name;
  }
  return "unknown";
}

std::string keyHelpText() {
  return "curtain view keys:\n"
         "  left drag        orbit around the target\n"
         "  middle or shift+left drag  pan\n"
         "  scroll           dolly towards / away from the target\n"
         "  W A S D, Q E     fly forward, left, back, right; down, up\n"
         "  Home             reset the camera\n"
         "  P                save PNG + EXR of the accumulation (sample count in the name)\n"
         "  Space            pause / resume refinement\n"
         "  + / -            increase / decrease the maximum ray depth\n"
         "  F1               this list\n"
         "  Esc              quit\n";
}

void WindowInput::setViewport(uint32_t, uint32_t height) { viewportHeight_ = std::max(height, 1u); }

void WindowInput::mouseButton(MouseButton button, bool pressed, bool shift) {
  if (!pressed) {
    drag_ = Drag::None;
    return;
  }
  if (button == MouseButton::Left) drag_ = shift ? Drag::Pan : Drag::Orbit;
  if (button == MouseButton::Middle) drag_ = Drag::Pan;
}

void WindowInput::cursor(double x, double y) {
  const float dx = float(x - lastX_), dy = float(y - lastY_);
  lastX_ = x;
  lastY_ = y;
  if (drag_ == Drag::Orbit) camera_.orbit(dx, dy);
  if (drag_ == Drag::Pan) camera_.pan(dx, dy, viewportHeight_);
}

void WindowInput::scroll(double steps) { camera_.dolly(float(steps)); }

void WindowInput::key(Key k, bool pressed) {
  if (int i = flyIndex(k); i >= 0) {
    held_[i] = pressed;
    return;
  }
  if (!pressed) return;
  switch (k) {
    case Key::Home: camera_.reset(); break;
    case Key::P: actions_.save = true; break;
    case Key::Space: actions_.togglePause = true; break;
    case Key::Plus: ++actions_.depthChange; break;
    case Key::Minus: --actions_.depthChange; break;
    case Key::F1: actions_.showHelp = true; break;
    case Key::Escape: actions_.quit = true; break;
    default: break;
  }
}

bool WindowInput::flying() const { return std::any_of(std::begin(held_), std::end(held_), [](bool b) { return b; }); }

void WindowInput::advance(float seconds) {
  glm::vec3 move(float(held_[3]) - float(held_[1]), float(held_[5]) - float(held_[4]),
                 float(held_[0]) - float(held_[2]));
  camera_.fly(move, seconds);
}

WindowActions WindowInput::takeActions() {
  WindowActions a = actions_;
  actions_ = {};
  return a;
}

}  // namespace curtain
