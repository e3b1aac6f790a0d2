// Playback controls: play/pause, loop, speed, frame step and a scrubber with frame and time.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "ui/panels/panels.h"

namespace manimo::ui {

void timeline_panel(EditorState& state) {
  Playback& p = state.playback;
  // Play and Pause share the width of the longer, so the row does not jump.
  if (ImGui::Button(p.playing ? "Pause" : "Play", ImVec2(button_width("Pause"), 0))) {
    if (!p.playing && !p.loop && !p.cyclic && p.time_s >= playback_duration_s(p)) p.time_s = 0;
    p.playing = !p.playing;
  }
  ImGui::SameLine();
  if (ImGui::ArrowButton("##prev", ImGuiDir_Left)) playback_step(p, -1);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##next", ImGuiDir_Right)) playback_step(p, 1);
  ImGui::SameLine();
  ImGui::Checkbox("loop", &p.loop);
  // The speed slider takes what is left of the row (60..110 px), with its label and the
  // 1x button after it; in a narrower window the three start a row of their own.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float after_slider = style.ItemInnerSpacing.x + ImGui::CalcTextSize("speed").x +
                             style.ItemSpacing.x + ImGui::CalcTextSize("1x").x +
                             2 * style.FramePadding.x;
  const float min_slider = 60, max_slider = 110;
  same_line_if_fits(min_slider + after_slider);
  ImGui::SetNextItemWidth(
      std::clamp(ImGui::GetContentRegionAvail().x - after_slider, min_slider, max_slider));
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
