// Playback controls: play/pause, loop, speed, frame step and a scrubber with frame and time.
#include <imgui.h>

#include "ui/panels/panels.h"

namespace manimo::ui {

void timeline_panel(EditorState& state) {
  Playback& p = state.playback;
  if (ImGui::Button(p.playing ? "Pause" : "Play", ImVec2(60, 0))) {
    if (!p.playing && !p.loop && !p.cyclic && p.time_s >= playback_duration_s(p)) p.time_s = 0;
    p.playing = !p.playing;
  }
  ImGui::SameLine();
  if (ImGui::ArrowButton("##prev", ImGuiDir_Left)) playback_step(p, -1);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##next", ImGuiDir_Right)) playback_step(p, 1);
  ImGui::SameLine();
  ImGui::Checkbox("loop", &p.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  float speed = static_cast<float>(p.speed);
  if (ImGui::SliderFloat("speed", &speed, -2.0f, 3.0f, "%.2fx")) p.speed = speed;
  ImGui::SameLine();
  if (ImGui::SmallButton("1x")) p.speed = 1;
  const int last = std::max(0, p.frame_count - 1);
  int frame = playback_frame(p);
  ImGui::SetNextItemWidth(-200);
  char fmt[64];
  std::snprintf(fmt, sizeof fmt, "frame %%d / %d", last);
  if (ImGui::SliderInt("##scrub", &frame, 0, last, fmt)) {
    p.playing = false;
    p.time_s = frame * p.frame_time_s;
  }
  ImGui::SameLine();
  ImGui::Text("t = %.2f / %.2f s%s", p.time_s, playback_duration_s(p), p.cyclic ? "  (cycle)" : "");
}

}  // namespace manimo::ui
