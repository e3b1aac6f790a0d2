// Keeps a key press visible to ImGui for at least one frame. ImGui 1.86 reads keys as
// io.KeysDown[] once a frame (it has no input queue before 1.87), so a key pressed and
// released between two frames (a quick tap, or any tap while a frame is slow) was never
// seen: Ctrl+O tapped did nothing and the path typed next went to the plot's shortcuts,
// Enter tapped in the path field did not open it. Plain data: the window feeds it GLFW's
// key events and applies it to io.KeysDown around each poll.
#pragma once
#include <vector>

namespace manimo::app {

// A chord tapped across a poll boundary (Ctrl pressed before one poll, A pressed and released
// and Ctrl released during it: what a loaded machine makes of a quick Ctrl+A) would reach
// ImGui as A without Ctrl, so a modifier released in a poll in which another key was pressed
// stays down for that frame too.
struct KeyLatch {
  static constexpr int kKeys = 512;  // ImGui 1.86's io.KeysDown size
  std::vector<bool> pressed_in_poll = std::vector<bool>(kKeys, false);
  std::vector<int> tapped;              // pressed and released in the last poll: held for one frame
  std::vector<int> releases;            // taps to release before the next poll
  std::vector<int> modifiers_released;  // modifiers released in this poll (GLFW codes 340-347)
  bool other_pressed = false;           // a key that is not a modifier was pressed in this poll
};

// Before polling events: the keys held down for last frame's taps are released.
void key_latch_begin_poll(KeyLatch& latch, bool* keys_down);
// One key event from the window system (GLFW's key callback, before ImGui's sees it).
void key_latch_event(KeyLatch& latch, int key, bool pressed);
// After polling: keys tapped during the poll are down for this frame.
void key_latch_end_poll(KeyLatch& latch, bool* keys_down);

}  // namespace manimo::app
