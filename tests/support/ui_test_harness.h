// A windowless ImGui context for driving the editor in tests (as imgui's example_null):
// display size set, font atlas built, no backend. Input is fed through io fields (ImGui
// 1.86 has no Add*Event API): mouse position and buttons, wheel, and KeysDown with the
// GLFW key codes the editor's KeyCodes default to.
#pragma once
#include <imgui.h>

#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "ui/actions/editor_actions.h"
#include "ui/actions/editor_state.h"
#include "ui/model/plot_view.h"
#include "ui/panels/editor.h"

namespace manimo::test {

constexpr int kKeySpace = 32, kKeyRight = 262, kKeyLeft = 263, kKeyDown = 264, kKeyUp = 265;

struct HeadlessImGui {
  explicit HeadlessImGui(float w = 1280, float h = 720) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(w, h);
    io.DeltaTime = 1.0f / 60.0f;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int tw = 0, th = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &tw, &th);
    io.KeyMap[ImGuiKey_Space] = kKeySpace;
    io.KeyMap[ImGuiKey_RightArrow] = kKeyRight;
    io.KeyMap[ImGuiKey_LeftArrow] = kKeyLeft;
    io.KeyMap[ImGuiKey_DownArrow] = kKeyDown;
    io.KeyMap[ImGuiKey_UpArrow] = kKeyUp;
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;
};

// One editor frame: NewFrame, the editor, Render. Keys pressed for this frame are released
// afterwards (so each call to press() is one key press).
inline ui::SceneRequest editor_step(ui::EditorState& state, const ui::Engine& engine,
                                    std::vector<int> keys_this_frame = {}, bool ctrl = false) {
  ImGuiIO& io = ImGui::GetIO();
  for (int k : keys_this_frame) io.KeysDown[k] = true;
  io.KeyCtrl = ctrl;
  ImGui::NewFrame();
  ui::SceneRequest req = ui::editor_frame(state, engine, render::ViewportImage{}, 1.0 / 60.0);
  ImGui::Render();
  for (int k : keys_this_frame) io.KeysDown[k] = false;
  io.KeyCtrl = false;
  io.MouseWheel = 0;
  return req;
}

inline void mouse_at(double x, double y) {
  ImGui::GetIO().MousePos = ImVec2(static_cast<float>(x), static_cast<float>(y));
}
inline void mouse_button(int button, bool down) { ImGui::GetIO().MouseDown[button] = down; }
inline void mouse_wheel(float steps) { ImGui::GetIO().MouseWheel = steps; }

// Runs two frames so windows exist and the plot has fitted itself; returns the canvas rect.
inline ui::ScreenRect settle(ui::EditorState& state, const ui::Engine& engine) {
  mouse_at(-1, -1);
  editor_step(state, engine);
  editor_step(state, engine);
  return ui::active_space(state)->plot.last_rect;
}

// Where a plotted position of the active space is on screen.
inline ui::Vec2d screen_of(const ui::EditorState& state, ui::Vec2d plotted) {
  const ui::LoadedSpace* s = ui::active_space(state);
  return ui::space_to_screen(s->plot.view, s->plot.last_rect, plotted);
}

// Editor frames until no build is pending: before each frame, waits for the running jobs
// (each frame then publishes what finished and starts what is queued).
inline void step_until_built(ui::EditorState& state, const ui::Engine& engine,
                             int max_frames = 20000) {
  for (int i = 0; i < max_frames && ui::editor_builds_pending(state); ++i) {
    ui::editor_wait_for_running_jobs(state);
    editor_step(state, engine);
  }
}

// A gate a fake engine's slow work waits at until the test opens it. Opened on destruction
// too: declare it after the EditorState, so a failing test never leaves a job waiting forever.
struct Gate {
  std::shared_ptr<std::promise<void>> promise = std::make_shared<std::promise<void>>();
  std::shared_future<void> opened = promise->get_future().share();
  bool is_open = false;
  void open() {
    if (!is_open) promise->set_value(), is_open = true;
  }
  ~Gate() { open(); }
};

// Hover, press, release: three frames, as a real mouse click.
inline void click(ui::EditorState& state, const ui::Engine& engine, ui::Vec2d screen, int button) {
  mouse_at(screen.x, screen.y);
  editor_step(state, engine);  // hover first, as a real mouse does
  mouse_button(button, true);
  editor_step(state, engine);
  mouse_button(button, false);
  editor_step(state, engine);
}

// A 3-joint skeleton (root with 6 channels, two 3-channel joints, an End Site) and a
// `frames`-frame motion whose root moves along +Z.
inline Motion tiny_motion(int frames, double x_offset = 0) {
  Skeleton s;
  using C = Channel;
  s.joints.push_back(
      {"Hips",
       -1,
       {0, 90, 0},
       {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation},
       false,
       "",
       {}});
  s.joints.push_back(
      {"Chest", 0, {0, 20, 0}, {C::Zrotation, C::Xrotation, C::Yrotation}, false, "", {}});
  s.joints.push_back({"RightHand",
                      1,
                      {-30, 0, 0},
                      {C::Zrotation, C::Xrotation, C::Yrotation},
                      true,
                      "",
                      {-10, 0, 0}});
  Motion m = make_rest_motion(s, frames, 1.0 / 30.0);
  for (int f = 0; f < frames; ++f) m.translation(f, 0) = Eigen::Vector3d(x_offset, 90, 2.0 * f);
  return m;
}

}  // namespace manimo::test
