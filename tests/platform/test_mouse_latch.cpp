// The end of a drag is not lost when its last moves and the release arrive between the same
// two frames (ImGui 1.86 reads the mouse once a frame): the window's mouse latch, driven
// like the GLFW backend drives io.MouseDown, and checked with a real ImGui drag field.
#include <doctest/doctest.h>
#include <imgui.h>

#include "app/platform/mouse_latch.h"

using namespace manimo::app;

TEST_CASE("a release that comes with movement is held for one frame") {
  MouseLatch latch;
  bool down[MouseLatch::kButtons] = {};
  down[0] = true;
  mouse_latch_apply(latch, down, 10, 10);  // pressed
  CHECK(down[0]);
  down[0] = false;
  mouse_latch_apply(latch, down, 50, 10);  // moved and released in one poll
  CHECK(down[0]);                          // still down: the movement counts as dragging
  down[0] = false;
  mouse_latch_apply(latch, down, 50, 10);  // next frame: the release goes through
  CHECK_FALSE(down[0]);
  mouse_latch_apply(latch, down, 50, 10);
  CHECK_FALSE(down[0]);
}

TEST_CASE("a release without movement, and other buttons, are left alone") {
  MouseLatch latch;
  bool down[MouseLatch::kButtons] = {};
  down[1] = true;
  mouse_latch_apply(latch, down, 5, 5);
  down[1] = false;
  mouse_latch_apply(latch, down, 5, 5);  // released where it was: no delay
  CHECK_FALSE(down[1]);
  for (int i = 0; i < MouseLatch::kButtons; ++i) CHECK_FALSE(down[i]);
}

TEST_CASE("a press right after a held release is seen") {
  MouseLatch latch;
  bool down[MouseLatch::kButtons] = {};
  down[0] = true;
  mouse_latch_apply(latch, down, 0, 0);
  down[0] = false;
  mouse_latch_apply(latch, down, 8, 0);  // held
  CHECK(down[0]);
  down[0] = true;                        // pressed again before the next frame
  mouse_latch_apply(latch, down, 8, 0);
  CHECK(down[0]);
  down[0] = false;
  mouse_latch_apply(latch, down, 8, 0);  // released in place: through at once
  CHECK_FALSE(down[0]);
}

namespace {
// One ImGui frame with a drag field; the mouse as the backend would set it, then the latch.
float drag_frame(MouseLatch* latch, float& value, ImVec2 pos, bool button) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(400, 200);
  io.DeltaTime = 1.0f / 60;
  io.MousePos = pos;
  io.MouseDown[0] = button;
  if (latch) mouse_latch_apply(*latch, io.MouseDown, pos.x, pos.y);
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(400, 200));
  ImGui::Begin("w", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
  ImGui::SetNextItemWidth(200);
  ImGui::DragFloat("x", &value, 0.25f, -1000, 1000, "%.0f");
  ImGui::End();
  ImGui::Render();
  return value;
}

// A 40-pixel drag (10 units at 0.25 a pixel) whose last 36 pixels and release come in one
// frame, as on a slow frame: press, one 4-pixel step, then the rest with the release.
float slow_drag(bool with_latch) {
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  ImGui::GetIO().Fonts->GetTexDataAsAlpha8(&pixels, &w, &h);
  MouseLatch latch;
  MouseLatch* l = with_latch ? &latch : nullptr;
  float value = 0;
  const float y = 10, x0 = 100;  // inside the field (the first row of the window)
  drag_frame(l, value, ImVec2(x0, y), false);
  drag_frame(l, value, ImVec2(x0, y), false);
  drag_frame(l, value, ImVec2(x0, y), true);
  drag_frame(l, value, ImVec2(x0 + 4, y), true);
  drag_frame(l, value, ImVec2(x0 + 40, y), false);
  drag_frame(l, value, ImVec2(x0 + 40, y), false);
  drag_frame(l, value, ImVec2(x0 + 40, y), false);
  ImGui::DestroyContext(ctx);
  return value;
}
}  // namespace

TEST_CASE("an ImGui drag field gets the whole drag when its tail comes with the release") {
  const float without = slow_drag(false);
  const float with = slow_drag(true);
  MESSAGE("40-pixel drag, tail and release in one frame: " << without << " without the latch, "
                                                           << with << " with it");
  CHECK(without < 2);  // what the editor did: the tail was lost
  CHECK(with == doctest::Approx(10).epsilon(0.05));
}
