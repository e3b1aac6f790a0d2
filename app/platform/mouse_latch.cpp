#include "app/platform/mouse_latch.h"

namespace manimo::app {

void mouse_latch_move(MouseLatch& latch, float x, float y) {
  latch.queue.push_back({MouseEvent::kMove, x, y, 0, false});
}

void mouse_latch_button(MouseLatch& latch, int button, bool down) {
  if (button < 0 || button >= MouseLatch::kButtons) return;
  latch.queue.push_back({MouseEvent::kButton, 0, 0, button, down});
}

bool mouse_latch_apply(MouseLatch& latch, bool* mouse_down, float* mouse_x, float* mouse_y) {
  unsigned changed = 0;  // buttons that changed this frame
  bool moved = false, consumed_move = false;
  while (!latch.queue.empty()) {
    const MouseEvent& e = latch.queue.front();
    if (e.kind == MouseEvent::kMove) {
      if (changed) break;  // moved after a press or release: ImGui must see the button first
      moved = moved || !latch.has_pos || e.x != latch.x || e.y != latch.y;
      latch.x = e.x, latch.y = e.y, latch.has_pos = true;
      consumed_move = true;
    } else if (e.down != latch.down[e.button]) {
      const unsigned bit = 1u << e.button;
      if (changed & bit) break;     // a second change of it: next frame
      if (!e.down && moved) break;  // a drag's tail: shown down, released next
      changed |= bit;
      latch.down[e.button] = e.down;
    }
    latch.queue.pop_front();
  }
  for (int i = 0; i < MouseLatch::kButtons; ++i) mouse_down[i] = latch.down[i];
  if (latch.has_pos && (consumed_move || !latch.queue.empty()))
    *mouse_x = latch.x, *mouse_y = latch.y;
  return !latch.queue.empty();
}

}  // namespace manimo::app
