#include "app/platform/mouse_latch.h"

namespace manimo::app {

void mouse_latch_apply(MouseLatch& latch, bool* mouse_down, float x, float y) {
  const bool moved = latch.has_last && (x != latch.x_last || y != latch.y_last);
  for (int i = 0; i < MouseLatch::kButtons; ++i) {
    if (latch.held[i]) {
      latch.held[i] = false;  // held one frame already: the release (or a new press) goes through
    } else if (latch.down_last[i] && !mouse_down[i] && moved) {
      mouse_down[i] = true;
      latch.held[i] = true;
    }
    latch.down_last[i] = mouse_down[i];
  }
  latch.x_last = x;
  latch.y_last = y;
  latch.has_last = true;
}

}  // namespace manimo::app
