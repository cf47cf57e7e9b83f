#include "window_script.h"

#include <fstream>
#include <sstream>

namespace curtain {

namespace {
bool readAll(std::istringstream& in) {
  std::string extra;
  return !(in >> extra);
}
}  // namespace

Result<std::vector<ScriptEvent>> parseWindowScript(const std::string& text, const std::string& where) {
  std::vector<ScriptEvent> events;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream in(line);
    std::string verb;
    if (!(in >> verb)) continue;
    auto bad = [&](const std::string& why) {
      return makeError(where + ":" + std::to_string(number), why + " in '" + line + "'");
    };
    ScriptEvent e{};
    e.line = number;
    if (verb == "frame" || verb == "frames") {
      e.kind = ScriptEvent::Kind::Frames;
      long long n = 0;
      if (!(in >> n) || n < 1 || n > 1000000 || !readAll(in)) return bad("expected 'frame N' with N >= 1");
      e.count = uint32_t(n);
    } else if (verb == "drag") {
      e.kind = ScriptEvent::Kind::Drag;
      std::string button;
      if (!(in >> button >> e.x0 >> e.y0 >> e.x1 >> e.y1) || !readAll(in)) {
        return bad("expected 'drag left|middle|right|shift-left X0 Y0 X1 Y1'");
      }
      if (button == "left") e.button = MouseButton::Left;
      else if (button == "middle") e.button = MouseButton::Middle;
      else if (button == "right") e.button = MouseButton::Right;
      else if (button == "shift-left") e.shift = true;
      else return bad("unknown mouse button '" + button + "'");
    } else if (verb == "key") {
      e.kind = ScriptEvent::Kind::Key;
      std::string name;
      if (!(in >> name)) return bad("expected 'key NAME [FRAMES]'");
      e.key = keyFromName(name);
      if (e.key == Key::Unknown) return bad("unknown key '" + name + "'");
      long long n = 0;
      if (in >> n) {
        if (n < 1 || n > 1000000) return bad("frames held must be >= 1");
        e.count = uint32_t(n);
      } else if (!in.eof()) {
        return bad("expected a frame count after the key name");
      }
      if (!readAll(in)) return bad("unexpected text after the key");
    } else if (verb == "scroll") {
      e.kind = ScriptEvent::Kind::Scroll;
      if (!(in >> e.steps) || !readAll(in)) return bad("expected 'scroll STEPS'");
    } else if (verb == "resize") {
      e.kind = ScriptEvent::Kind::Resize;
      long long w = 0, h = 0;
      if (!(in >> w >> h) || w < 1 || h < 1 || w > 16384 || h > 16384 || !readAll(in)) {
        return bad("expected 'resize W H' with 1 <= W, H <= 16384");
      }
      e.width = uint32_t(w);
      e.height = uint32_t(h);
    } else if (verb == "screenshot") {
      e.kind = ScriptEvent::Kind::Screenshot;
      if (!(in >> e.path) || !readAll(in)) return bad("expected 'screenshot FILE.png'");
    } else {
      return bad("unknown event '" + verb + "'");
    }
    events.push_back(e);
  }
  return events;
}

Result<std::vector<ScriptEvent>> loadWindowScript(const std::filesystem::path& path) {
  std::ifstream f(path);
  if (!f) return makeError(path.string(), "cannot open the script");
  std::stringstream s;
  s << f.rdbuf();
  return parseWindowScript(s.str(), path.string());
}

bool ScriptPlayer::beforeFrame(WindowInput& input, ScriptHost& host) {
  if (framesLeft_ > 0) {
    --framesLeft_;
    return true;
  }
  if (held_ != Key::Unknown) {
    input.key(held_, false);
    held_ = Key::Unknown;
  }
  while (next_ < events_.size()) {
    const ScriptEvent& e = events_[next_++];
    switch (e.kind) {
      case ScriptEvent::Kind::Frames:
        framesLeft_ = e.count - 1;
        return true;
      case ScriptEvent::Kind::Drag: {
        // Eight cursor steps, like a real drag's stream of motion events.
        input.cursor(e.x0, e.y0);
        input.mouseButton(e.button, true, e.shift);
        for (int i = 1; i <= 8; ++i) {
          input.cursor(e.x0 + (e.x1 - e.x0) * i / 8.0, e.y0 + (e.y1 - e.y0) * i / 8.0);
        }
        input.mouseButton(e.button, false, e.shift);
        break;
      }
      case ScriptEvent::Kind::Key:
        input.key(e.key, true);
        if (e.count > 0) {
          held_ = e.key;
          framesLeft_ = e.count - 1;
          return true;
        }
        input.key(e.key, false);
        break;
      case ScriptEvent::Kind::Scroll: input.scroll(e.steps); break;
      case ScriptEvent::Kind::Resize: host.resizeWindow(e.width, e.height); break;
      case ScriptEvent::Kind::Screenshot: host.saveScreenshot(e.path); break;
    }
  }
  return false;
}

}  // namespace curtain
