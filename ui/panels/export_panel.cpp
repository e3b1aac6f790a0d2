// Export: the synthesised motion, the pinned points (named), an N x M grid, the strip, and
// the space file.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "ui/actions/editor_actions.h"
#include "ui/panels/panels.h"

namespace manimo::ui {

void export_panel(EditorState& state, const Engine& engine) {
  ExportState& e = state.exporting;
  // One folder for every output (BVH, pinned, grid, F12 screenshots); kept in the settings.
  ImGui::TextUnformatted("Export folder (relative names below go here)");
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##export_dir", "the current directory", &state.settings.export_dir);
  // The whole path, wrapped: a long one must not lose its end.
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("%s", editor_output_path(state, ".").c_str());
  ImGui::PopStyleColor();
  ImGui::Separator();
  ImGui::TextUnformatted("Synthesised motion (Ctrl+E)");
  ImGui::SetNextItemWidth(-90);
  ImGui::InputText("##bvh_path", &e.path);
  ImGui::SameLine();
  if (ImGui::Button("Export BVH")) editor_export_current(state, engine, e.path);
  ImGui::Separator();

  LoadedSpace* space = active_space(state);
  ImGui::Text("Pinned points: %zu", space ? space->pins.size() : 0);
  if (ImGui::Button("Pin current point (P)")) editor_pin_current(state);
  if (space) {
    int remove = -1;
    for (size_t i = 0; i < space->pins.size(); ++i) {
      PinnedPoint& pin = space->pins[i];
      ImGui::PushID(static_cast<int>(i));
      ImGui::Checkbox("##sel", &pin.selected);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(110);
      ImGui::InputText("##name", &pin.name);
      ImGui::SameLine();
      if (pin.coords.empty())
        ImGui::Text("(%.3g, %.3g)", pin.at.x, pin.at.y);
      else
        ImGui::TextUnformatted(coordinates_text(pin.coords, 3).c_str());
      ImGui::SameLine();
      if (ImGui::SmallButton("go")) editor_synthesize_pin(state, engine, PinnedPoint(pin));
      ImGui::SameLine();
      if (ImGui::SmallButton("x")) remove = static_cast<int>(i);
      ImGui::PopID();
    }
    if (remove >= 0) space->pins.erase(space->pins.begin() + remove);
  }
  ImGui::SetNextItemWidth(-130);
  ImGui::InputText("##pinned_dir", &e.pinned_dir);
  ImGui::SameLine();
  if (ImGui::Button("Export pinned")) editor_export_pinned(state, engine, e.pinned_dir);
  ImGui::Separator();

  ImGui::TextUnformatted("Grid of N x M motions across the space");
  ImGui::PushItemWidth(80);
  ImGui::InputInt("N (rows)", &e.grid_n);
  ImGui::SameLine();
  ImGui::InputInt("M (cols)", &e.grid_m);
  ImGui::PopItemWidth();
  e.grid_n = std::max(1, e.grid_n), e.grid_m = std::max(1, e.grid_m);
  ImGui::SetNextItemWidth(-130);
  ImGui::InputText("##grid_dir", &e.grid_dir);
  ImGui::SameLine();
  if (ImGui::Button("Export grid"))
    editor_export_grid(state, engine, e.grid_dir, e.grid_n, e.grid_m);
  ImGui::Separator();

  ImGui::Text("Strip: %zu motions (shift-drag a line in the plot)", state.strip.motions.size());
  ImGui::SetNextItemWidth(80);
  if (ImGui::InputInt("motions", &state.strip.count))
    state.strip.count = std::clamp(state.strip.count, 2, 50);
  ImGui::SetNextItemWidth(-130);
  ImGui::InputText("##strip_dir", &e.strip_dir);
  ImGui::SameLine();
  if (ImGui::Button("Export strip")) editor_export_strip(state, engine, e.strip_dir);
  bool side = state.strip.side_view;
  if (ImGui::Checkbox("side view (key 3; 1: front)", &side))
    editor_view_preset(state, side ? render::ViewPreset::Side : render::ViewPreset::Front);
  ImGui::Separator();

  ImGui::TextUnformatted("Space file (Ctrl+S save, Ctrl+O open)");
  ImGui::SetNextItemWidth(
      -(button_width("Save") + button_width("Save as...") + button_width("Open") + 24));
  ImGui::InputText("##space_path", &e.space_path);
  ImGui::SameLine();
  if (ImGui::Button("Save")) editor_save_space(state, engine, e.space_path);
  ImGui::SameLine();
  if (ImGui::Button("Save as...")) editor_show_save_dialog(state);
  ImGui::SameLine();
  if (ImGui::Button("Open")) editor_open_space(state, engine, e.space_path);
}

}  // namespace manimo::ui
