// Window input (the path GLFW callbacks and scripts share) and the script format.
#include <gtest/gtest.h>

#include "render/window_input.h"
#include "render/window_script.h"

namespace curtain {
namespace {

Camera makeCamera() {
  Camera c;
  c.position = {0.0f, 1.0f, 5.0f};
  c.target = {0.0f, 0.0f, 0.0f};
  return c;
}

TEST(WindowInput, LeftDragOrbitsShiftOrMiddleDragPans) {
  CameraController cc(makeCamera());
  WindowInput in(cc);
  in.setViewport(200, 100);
  in.cursor(10, 10);  // moving without a button does nothing
  EXPECT_FALSE(cc.modified());
  in.mouseButton(MouseButton::Left, true, false);
  in.cursor(30, 10);
  in.mouseButton(MouseButton::Left, false, false);
  EXPECT_NEAR(cc.yaw(), -20.0f * CameraControlTuning{}.orbitRadiansPerPixel, 1e-6f);
  EXPECT_EQ(cc.target(), glm::vec3(0.0f));
  for (bool middle : {true, false}) {
    CameraController pc(makeCamera());
    WindowInput pin(pc);
    pin.setViewport(200, 100);
    pin.cursor(0, 0);
    pin.mouseButton(middle ? MouseButton::Middle : MouseButton::Left, true, !middle);
    pin.cursor(10, 0);
    EXPECT_NE(pc.target(), glm::vec3(0.0f));
    EXPECT_EQ(pc.yaw(), 0.0f);
  }
}

TEST(WindowInput, HeldFlyKeysMoveOnlyWhileHeld) {
  CameraController cc(makeCamera());
  WindowInput in(cc);
  in.key(Key::W, true);
  EXPECT_TRUE(in.flying());
  in.advance(0.1f);
  glm::vec3 t = cc.target();
  EXPECT_LT(t.z, 0.0f);  // forward is -z here
  in.key(Key::W, false);
  in.advance(0.1f);
  EXPECT_EQ(cc.target(), t);
  in.key(Key::E, true);
  in.advance(0.1f);
  EXPECT_GT(cc.target().y, t.y);
}

TEST(WindowInput, KeysBecomeActions) {
  CameraController cc(makeCamera());
  WindowInput in(cc);
  for (Key k : {Key::P, Key::Space, Key::Plus, Key::Plus, Key::Minus, Key::F1}) in.key(k, true);
  WindowActions a = in.takeActions();
  EXPECT_TRUE(a.save && a.togglePause && a.showHelp);
  EXPECT_FALSE(a.quit);
  EXPECT_EQ(a.depthChange, 1);
  EXPECT_FALSE(in.takeActions().save);  // taken once
  in.key(Key::Escape, true);
  EXPECT_TRUE(in.takeActions().quit);
  in.scroll(1.0);
  in.key(Key::Home, true);
  EXPECT_FALSE(cc.modified());
}

TEST(WindowScript, ParsesEveryEvent) {
  auto r = parseWindowScript(
      "frame 3\n# comment\n\ndrag shift-left 1 2 3 4  # pan\nkey W 5\nkey home\nscroll -1.5\n"
      "resize 320 200\nscreenshot a.png\n",
      "s.txt");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const std::vector<ScriptEvent>& e = r.value();
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(e[0].count, 3u);
  EXPECT_TRUE(e[1].shift);
  EXPECT_EQ(e[1].y1, 4.0);
  EXPECT_EQ(e[2].key, Key::W);
  EXPECT_EQ(e[2].count, 5u);
  EXPECT_EQ(e[3].key, Key::Home);
  EXPECT_EQ(e[3].count, 0u);
  EXPECT_EQ(e[4].steps, -1.5);
  EXPECT_EQ(e[5].width, 320u);
  EXPECT_EQ(e[6].path, "a.png");
}

TEST(WindowScript, ErrorsNameFileLineAndProblem) {
  struct Case {
    const char* text;
    const char* expect;
  };
  for (Case c : {Case{"frame 0", "s.txt:1: expected 'frame N'"}, Case{"\nkey Nope", "s.txt:2: unknown key 'Nope'"},
                 Case{"drag left 1 2 3", "s.txt:1: expected 'drag"}, Case{"resize 0 10", "s.txt:1: expected 'resize"},
                 Case{"jump", "s.txt:1: unknown event 'jump'"}, Case{"frame 2 x", "s.txt:1: expected 'frame N'"}}) {
    auto r = parseWindowScript(c.text, "s.txt");
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_NE(r.error().message.find(c.expect), std::string::npos) << r.error().message;
  }
}

struct RecordingHost : ScriptHost {
  std::vector<std::string> calls;
  void resizeWindow(uint32_t w, uint32_t h) override { calls.push_back("resize " + std::to_string(w) + "x" + std::to_string(h)); }
  void saveScreenshot(const std::string& path) override { calls.push_back("shot " + path); }
};

TEST(WindowScript, PlayerAppliesEventsBetweenFrames) {
  auto events = parseWindowScript("frame 2\ndrag left 0 0 40 0\nkey W 2\nresize 10 20\nscreenshot x.png\n", "s");
  ASSERT_TRUE(events.ok());
  ScriptPlayer player(events.value());
  CameraController cc(makeCamera());
  WindowInput in(cc);
  RecordingHost host;
  EXPECT_TRUE(player.beforeFrame(in, host));  // frame 1 of 2
  EXPECT_TRUE(player.beforeFrame(in, host));  // frame 2 of 2
  EXPECT_FALSE(cc.modified());
  EXPECT_TRUE(player.beforeFrame(in, host));  // the drag, then W held: frame 1 of 2
  EXPECT_NE(cc.yaw(), 0.0f);
  EXPECT_TRUE(in.flying());
  EXPECT_TRUE(player.beforeFrame(in, host));  // W still held
  EXPECT_TRUE(in.flying());
  EXPECT_TRUE(host.calls.empty());
  EXPECT_FALSE(player.beforeFrame(in, host));  // W released, resize and screenshot, then the end
  EXPECT_FALSE(in.flying());
  EXPECT_EQ(host.calls, (std::vector<std::string>{"resize 10x20", "shot x.png"}));
}

}  // namespace
}  // namespace curtain
