// Presents the mouse to ImGui one change at a time. ImGui 1.86's GLFW backend reads the
// cursor and the buttons once a frame (no input queue before 1.87), so when a frame is slow
// (a re-solve per drag step, a loaded machine, a sanitizer build) everything the mouse did
// meanwhile collapses into one state: the last moves of a drag arrive with the release, and
// ImGui, seeing the button up, drops them (a dragged value stopped short: 1 cm of a 10 cm
// drag; a drag on the plot did not synthesise where it ended); a release and the next press
// vanish, and the first drag goes on into the next field. The latch queues GLFW's cursor and
// button events and lets each frame consume them up to the first change that ImGui could not
// tell apart from the others (as 1.87's input "trickling" does), and it also holds a release
// back one frame when the cursor moved in that frame with the button down.
// Plain data: the window feeds it GLFW's events and applies it after the backend's new frame.
#pragma once
#include <deque>

namespace manimo::app {

struct MouseEvent {
  enum Kind { kMove, kButton } kind = kMove;
  float x = 0, y = 0;  // kMove: the cursor, in window coordinates
  int button = 0;      // kButton
  bool down = false;   // kButton
};

struct MouseLatch {
  static constexpr int kButtons = 5;  // ImGui 1.86's io.MouseDown size
  std::deque<MouseEvent> queue;       // not yet shown to ImGui
  bool down[kButtons] = {};           // as shown to ImGui
  float x = 0, y = 0;                 // as shown to ImGui, once has_pos
  bool has_pos = false;
};

// Events from the window system (GLFW's cursor and button callbacks).
void mouse_latch_move(MouseLatch& latch, float x, float y);
void mouse_latch_button(MouseLatch& latch, int button, bool down);

// After the backend set this frame's io.MouseDown and io.MousePos: consumes this frame's share
// of the queue and writes what ImGui should see. The position is left as the backend set it
// when nothing is queued or consumed (so a cursor that left the window stays unknown to ImGui).
// True when events are left for later frames (the caller should not wait for new events).
bool mouse_latch_apply(MouseLatch& latch, bool* mouse_down, float* mouse_x, float* mouse_y);

}  // namespace manimo::app
