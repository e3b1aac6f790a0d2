#include "app/platform/key_latch.h"

#include <algorithm>

namespace manimo::app {

namespace {
bool valid(int key) { return key >= 0 && key < KeyLatch::kKeys; }
// GLFW_KEY_LEFT_SHIFT .. GLFW_KEY_RIGHT_SUPER (left and right Shift, Control, Alt, Super).
bool modifier(int key) { return key >= 340 && key <= 347; }
}  // namespace

void key_latch_begin_poll(KeyLatch& latch, bool* keys_down) {
  for (int k : latch.releases) keys_down[k] = false;
  latch.releases.clear();
  latch.tapped.clear();
  latch.modifiers_released.clear();
  latch.other_pressed = false;
  std::fill(latch.pressed_in_poll.begin(), latch.pressed_in_poll.end(), false);
}

void key_latch_event(KeyLatch& latch, int key, bool pressed) {
  if (!valid(key)) return;
  if (pressed) {
    latch.pressed_in_poll[key] = true;
    latch.other_pressed = latch.other_pressed || !modifier(key);
    // Pressed again after a tap in the same poll: it is down now, not tapped.
    latch.tapped.erase(std::remove(latch.tapped.begin(), latch.tapped.end(), key),
                       latch.tapped.end());
  } else if (latch.pressed_in_poll[key] &&
             std::find(latch.tapped.begin(), latch.tapped.end(), key) == latch.tapped.end()) {
    latch.tapped.push_back(key);
  } else if (!pressed && modifier(key)) {
    latch.modifiers_released.push_back(key);  // held since an earlier poll
  }
}

void key_latch_end_poll(KeyLatch& latch, bool* keys_down) {
  if (latch.other_pressed)
    for (int m : latch.modifiers_released)
      if (!keys_down[m] &&
          std::find(latch.tapped.begin(), latch.tapped.end(), m) == latch.tapped.end())
        latch.tapped.push_back(m);
  for (int k : latch.tapped) keys_down[k] = true;
  latch.releases = latch.tapped;
}

}  // namespace manimo::app
