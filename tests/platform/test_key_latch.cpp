// A key tapped between two frames is down for one frame (ImGui 1.86 reads key state once a
// frame): the window's key latch, driven with GLFW-like events and no window.
#include <doctest/doctest.h>

#include "app/platform/key_latch.h"

using namespace manimo::app;

namespace {
constexpr int kEnter = 257, kCtrl = 341, kO = 79;

// What ImGui's GLFW backend does with a key event: the key's state follows it at once.
struct Keys {
  bool down[KeyLatch::kKeys] = {};
  KeyLatch latch;
  void event(int key, bool pressed) {
    key_latch_event(latch, key, pressed);
    down[key] = pressed;
  }
};
}  // namespace

TEST_CASE("a tap within one poll is seen for one frame, then released") {
  Keys k;
  key_latch_begin_poll(k.latch, k.down);
  k.event(kEnter, true);
  k.event(kEnter, false);  // released before the frame: without the latch, never seen
  key_latch_end_poll(k.latch, k.down);
  CHECK(k.down[kEnter]);
  key_latch_begin_poll(k.latch, k.down);  // the next frame's poll, no events
  key_latch_end_poll(k.latch, k.down);
  CHECK_FALSE(k.down[kEnter]);
}

TEST_CASE("Ctrl+O tapped: both keys are down together for one frame") {
  Keys k;
  key_latch_begin_poll(k.latch, k.down);
  k.event(kCtrl, true);
  k.event(kO, true);
  k.event(kO, false);
  k.event(kCtrl, false);
  key_latch_end_poll(k.latch, k.down);
  CHECK(k.down[kCtrl]);
  CHECK(k.down[kO]);
  key_latch_begin_poll(k.latch, k.down);
  CHECK_FALSE(k.down[kCtrl]);
  CHECK_FALSE(k.down[kO]);
}

TEST_CASE("Ctrl held from the poll before, A tapped and Ctrl released in this one: Ctrl+A") {
  constexpr int kA = 65;
  Keys k;
  key_latch_begin_poll(k.latch, k.down);
  k.event(kCtrl, true);  // the chord starts just before a frame
  key_latch_end_poll(k.latch, k.down);
  CHECK(k.down[kCtrl]);
  key_latch_begin_poll(k.latch, k.down);
  k.event(kA, true);
  k.event(kA, false);
  k.event(kCtrl, false);  // without the latch's rule ImGui saw A alone
  key_latch_end_poll(k.latch, k.down);
  CHECK(k.down[kCtrl]);
  CHECK(k.down[kA]);
  key_latch_begin_poll(k.latch, k.down);
  key_latch_end_poll(k.latch, k.down);
  CHECK_FALSE(k.down[kCtrl]);
  CHECK_FALSE(k.down[kA]);
  // A modifier released on its own is released at once, as before.
  key_latch_begin_poll(k.latch, k.down);
  k.event(kCtrl, true);
  key_latch_end_poll(k.latch, k.down);
  key_latch_begin_poll(k.latch, k.down);
  k.event(kCtrl, false);
  key_latch_end_poll(k.latch, k.down);
  CHECK_FALSE(k.down[kCtrl]);
}

TEST_CASE("held keys are left to the events; a tap then a press stays down") {
  Keys k;
  key_latch_begin_poll(k.latch, k.down);
  k.event(kEnter, true);  // held across frames
  key_latch_end_poll(k.latch, k.down);
  CHECK(k.down[kEnter]);
  key_latch_begin_poll(k.latch, k.down);
  key_latch_end_poll(k.latch, k.down);
  CHECK(k.down[kEnter]);  // still held: the latch does not release it
  key_latch_begin_poll(k.latch, k.down);
  k.event(kEnter, false);  // released in a later poll: a normal release
  key_latch_end_poll(k.latch, k.down);
  CHECK_FALSE(k.down[kEnter]);

  key_latch_begin_poll(k.latch, k.down);
  k.event(kO, true);
  k.event(kO, false);
  k.event(kO, true);  // tapped and pressed again: it is down now
  key_latch_end_poll(k.latch, k.down);
  CHECK(k.down[kO]);
  key_latch_begin_poll(k.latch, k.down);
  key_latch_end_poll(k.latch, k.down);
  CHECK(k.down[kO]);                   // not released by the latch: the user still holds it
  key_latch_event(k.latch, -1, true);  // out-of-range codes (GLFW_KEY_UNKNOWN) are ignored
  key_latch_event(k.latch, 100000, false);
}
