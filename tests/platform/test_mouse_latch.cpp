// The mouse reaches ImGui one change at a time, so nothing a hand does between two frames is
// lost (ImGui 1.86 reads the mouse once a frame): the window's mouse latch, fed GLFW-like
// events, and checked on a real ImGui drag field.
#include <doctest/doctest.h>
#include <imgui.h>

#include "app/platform/mouse_latch.h"

using namespace manimo::app;

namespace {
struct Frame {
  bool down[MouseLatch::kButtons] = {};
  float x = -1, y = -1;
  bool pending = false;
};
Frame apply(MouseLatch& latch) {
  Frame f;
  f.pending = mouse_latch_apply(latch, f.down, &f.x, &f.y);
  return f;
}
}  // namespace

TEST_CASE("a drag whose tail comes with the release: the tail is shown with the button down") {
  MouseLatch latch;
  mouse_latch_move(latch, 10, 10);
  mouse_latch_button(latch, 0, true);
  Frame f = apply(latch);
  CHECK(f.down[0]);
  CHECK(f.x == 10);
  mouse_latch_move(latch, 30, 10);
  mouse_latch_move(latch, 50, 10);
  mouse_latch_button(latch, 0, false);  // all between two frames
  f = apply(latch);
  CHECK(f.down[0]);
  CHECK(f.x == 50);
  CHECK(f.pending);
  f = apply(latch);
  CHECK_FALSE(f.down[0]);
  CHECK(f.x == -1);  // the backend's own: the cursor did not move and nothing is left queued
  CHECK_FALSE(f.pending);
}

TEST_CASE("a release and the next press in one poll: up for a frame, then down where it was") {
  MouseLatch latch;
  mouse_latch_move(latch, 100, 0);
  mouse_latch_button(latch, 0, true);
  apply(latch);
  mouse_latch_button(latch, 0, false);
  mouse_latch_move(latch, 300, 0);  // to the next field
  mouse_latch_button(latch, 0, true);
  mouse_latch_move(latch, 290, 0);
  Frame f = apply(latch);
  CHECK_FALSE(f.down[0]);
  CHECK(f.x == 100);  // released where the first drag ended
  f = apply(latch);
  CHECK(f.down[0]);
  CHECK(f.x == 300);  // pressed where the hand pressed
  f = apply(latch);
  CHECK(f.down[0]);
  CHECK(f.x == 290);
  CHECK_FALSE(f.pending);
}

TEST_CASE("a click within one poll is seen down for a frame, then up") {
  MouseLatch latch;
  mouse_latch_move(latch, 5, 5);
  mouse_latch_button(latch, 1, true);
  mouse_latch_button(latch, 1, false);
  Frame f = apply(latch);
  CHECK(f.down[1]);
  f = apply(latch);
  CHECK_FALSE(f.down[1]);
  for (int i = 0; i < MouseLatch::kButtons; ++i) CHECK_FALSE(f.down[i]);
}

TEST_CASE("with nothing queued the backend's position is kept; bad buttons are ignored") {
  MouseLatch latch;
  mouse_latch_button(latch, -1, true);
  mouse_latch_button(latch, 99, true);
  Frame f = apply(latch);
  CHECK(f.x == -1);
  mouse_latch_move(latch, 7, 8);
  apply(latch);
  f = apply(latch);  // nothing new: e.g. the cursor left and the backend says so
  CHECK(f.x == -1);
}

namespace {
struct Drag {
  float x = 0, y = 0;
};

// One ImGui frame with two drag fields side by side; the mouse from the latch when given
// (without one, the caller set it as the 1.86 backend does).
void frame(MouseLatch* latch, Drag& v) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(400, 200);
  io.DeltaTime = 1.0f / 60;
  if (latch) {
    mouse_latch_apply(*latch, io.MouseDown, &io.MousePos.x, &io.MousePos.y);
  }
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(400, 200));
  ImGui::Begin("w", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
  ImGui::SetNextItemWidth(150);
  ImGui::DragFloat("##x", &v.x, 0.25f, -1000, 1000, "%.0f");
  ImGui::SameLine(200);
  ImGui::SetNextItemWidth(150);
  ImGui::DragFloat("##y", &v.y, 0.25f, -1000, 1000, "%.0f");
  ImGui::End();
  ImGui::Render();
}

// Events as one poll delivers them; `latch` null: what ImGui 1.86's backend made of them.
struct Hand {
  MouseLatch queue;
  bool was_down = false, pressed_in_poll = false;
  float x = 0, y = 0;
  void move(float nx, float ny) { mouse_latch_move(queue, x = nx, y = ny); }
  void button(bool d) {
    mouse_latch_button(queue, 0, d);
    if (d) pressed_in_poll = true;
    was_down = d;
  }
};

// Drags the X field right by 40 pixels and the Y field left by 40 (10 units each at 0.25 a
// pixel), as on slow frames: a frame sees the press and one 4-pixel step; the rest of the
// drag, the release, the move to the Y field and its press come in the next poll.
Drag slow_drags(bool with_latch) {
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  ImGui::GetIO().Fonts->GetTexDataAsAlpha8(&pixels, &w, &h);
  Drag v;
  Hand hand;
  MouseLatch latch;
  auto poll = [&] {
    if (with_latch) {
      for (const MouseEvent& e : hand.queue.queue) latch.queue.push_back(e);
    } else {
      ImGuiIO& io = ImGui::GetIO();
      io.MousePos = ImVec2(hand.x, hand.y);
      io.MouseDown[0] = hand.pressed_in_poll || hand.was_down;
    }
    hand.queue.queue.clear();
    hand.pressed_in_poll = false;
    frame(with_latch ? &latch : nullptr, v);
  };
  const float y = 10;
  hand.move(60, y);
  poll();
  poll();
  hand.button(true);
  poll();
  hand.move(64, y);
  poll();
  for (int s = 2; s <= 10; ++s) hand.move(60 + 4.0f * s, y);
  hand.button(false);
  hand.move(280, y);
  hand.button(true);
  poll();
  for (int s = 1; s <= 10; ++s) hand.move(280 - 4.0f * s, y);
  hand.button(false);
  for (int i = 0; i < 4; ++i) poll();
  ImGui::DestroyContext(ctx);
  return v;
}
}  // namespace

TEST_CASE("two drags on slow frames: each field gets its whole drag") {
  const Drag without = slow_drags(false), with = slow_drags(true);
  MESSAGE("drags of +10 and -10 on slow frames: x " << without.x << ", y " << without.y
                                                    << " without the latch; x " << with.x << ", y "
                                                    << with.y << " with it");
  CHECK(with.x == doctest::Approx(10).epsilon(0.05));
  CHECK(with.y == doctest::Approx(-10).epsilon(0.05));
  CHECK_FALSE((without.x == doctest::Approx(10).epsilon(0.05) &&
               without.y == doctest::Approx(-10).epsilon(0.05)));  // the old editor's loss
}
