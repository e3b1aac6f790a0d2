// The Target row: a wrist target typed or dragged (each change re-solves, so the plot's
// point follows the target live), the exact-correction toggle and the residual.
#include <imgui.h>

#include <string>

#include "ui/actions/target_actions.h"
#include "ui/panels/panels.h"

namespace manimo::ui {

void target_panel(EditorState& state, const Engine& engine) {
  TargetState& t = state.target;
  if (!t.enabled) same_line_if_fits(checkbox_width("target"));  // no row of its own while off
  bool changed = ImGui::Checkbox("target", &t.enabled);
  if (!t.enabled) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100);
  changed |= ImGui::Combo("##target_quantity", &t.quantity, "wrist_peak\0wrist_end\0");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(210);
  changed |= ImGui::DragScalarN("cm##target_value", ImGuiDataType_Double, t.value.data(), 3, 0.25f,
                                nullptr, nullptr, "%.1f");
  if (!t.layout_logged) {
    // Where the X and Y fields are, once, for scripts that drag them with a real mouse.
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const float field = (210.0f - 2 * ImGui::GetStyle().ItemInnerSpacing.x) / 3;
    const int y = static_cast<int>(0.5f * (lo.y + hi.y));
    const auto at = [&](int i) {
      return std::to_string(static_cast<int>(
                 lo.x + i * (field + ImGui::GetStyle().ItemInnerSpacing.x) + 0.5f * field)) +
             "," + std::to_string(y);
    };
    log_line(state.log, "layout target_x=" + at(0) + " target_y=" + at(1));
    t.layout_logged = true;
  }
  ImGui::SameLine();
  changed |= ImGui::Checkbox("exact", &t.exact);
  // A target given on the command line is solved as soon as a space is there.
  if (changed || (t.solves == 0 && state.active_space >= 0)) editor_solve_target(state, engine);
  if (t.solved) {
    ImGui::SameLine();
    ImGui::TextColored(t.outside ? ImVec4(1.0f, 0.6f, 0.3f, 1) : ImVec4(0.6f, 0.9f, 0.6f, 1),
                       "error %.2f cm%s", t.error_cm, t.outside ? " (outside)" : "");
  }
}

}  // namespace manimo::ui
