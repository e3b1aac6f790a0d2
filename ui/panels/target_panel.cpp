// The Target row: a wrist target typed or dragged (each change re-solves, so the plot's
// point follows the target live), the exact-correction toggle and the residual.
#include <imgui.h>

#include "ui/actions/target_actions.h"
#include "ui/panels/panels.h"

namespace manimo::ui {

void target_panel(EditorState& state, const Engine& engine) {
  TargetState& t = state.target;
  bool changed = ImGui::Checkbox("target", &t.enabled);
  if (!t.enabled) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100);
  changed |= ImGui::Combo("##target_quantity", &t.quantity, "wrist_peak\0wrist_end\0");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(210);
  changed |= ImGui::DragScalarN("cm##target_value", ImGuiDataType_Double, t.value.data(), 3,
                                0.25f, nullptr, nullptr, "%.1f");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("exact", &t.exact);
  if (changed) editor_solve_target(state, engine);
  if (t.solved) {
    ImGui::SameLine();
    ImGui::TextColored(t.outside ? ImVec4(1.0f, 0.6f, 0.3f, 1) : ImVec4(0.6f, 0.9f, 0.6f, 1),
                       "error %.2f cm%s", t.error_cm, t.outside ? " (outside)" : "");
  }
}

}  // namespace manimo::ui
