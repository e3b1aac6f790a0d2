// Keeps the end of a mouse drag visible to ImGui. ImGui 1.86's GLFW backend reads the
// cursor and the buttons once a frame (no input queue before 1.87), so when a frame is slow
// (a re-solve per drag step, a loaded machine, a sanitizer build) the last moves of a drag
// and the release arrive in the same poll: ImGui sees the button up at the final position
// and drops that frame's movement. A dragged value stopped short (1 cm of a 10 cm drag),
// and a drag on the plot did not synthesise where it ended. The latch holds such a release
// for one frame, so the movement is applied with the button down and the release comes next.
// Plain data: the window applies it to io.MouseDown after the backend's new frame.
#pragma once

namespace manimo::app {

struct MouseLatch {
  static constexpr int kButtons = 5;  // ImGui 1.86's io.MouseDown size
  bool down_last[kButtons] = {};      // as ImGui saw it last frame (after the latch)
  bool held[kButtons] = {};           // a release being held back this frame
  float x_last = 0, y_last = 0;
  bool has_last = false;
};

// After the backend set this frame's io.MouseDown and io.MousePos (x, y): a button that was
// down last frame and is up now while the cursor moved stays down for this frame.
void mouse_latch_apply(MouseLatch& latch, bool* mouse_down, float x, float y);

}  // namespace manimo::app
