// The point panel: typed coordinates (precise entry: x, y, or every axis for d >= 3), k, and
// plot display options (with the plotted axes for d >= 3).
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>
#include <string>

#include "ui/actions/editor_actions.h"
#include "ui/panels/panels.h"

namespace manimo::ui {

namespace {
// "axis 1\0axis 2\0...\0" for ImGui::Combo.
std::string axis_items(int dims) {
  std::string items;
  for (int a = 0; a < dims; ++a) items += plot_axis_name(a) + '\0';
  return items + '\0';
}

// Where the synthesis is (every coordinate for d > 2) and whether it is outside the data.
void synthesis_point_text(const EditorState& state) {
  if (!state.synth.active) return;
  // Each text on this row when it fits, else on a row of its own: never cut at the edge.
  char text[160];
  if (state.synth.point.size() > 2)
    std::snprintf(text, sizeof text, "at %s", coordinates_text(state.synth.point).c_str());
  else
    std::snprintf(text, sizeof text, "at (%.4g, %.4g)", state.synth.at.x, state.synth.at.y);
  same_line_if_fits(ImGui::CalcTextSize(text).x);
  ImGui::TextUnformatted(text);
  if (state.synth.output.outside_data) {
    std::snprintf(text, sizeof text, "outside the data (%.3g from the nearest sample)",
                  state.synth.output.nearest_distance);
    same_line_if_fits(ImGui::CalcTextSize(text).x);
    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", text);
  }
}
}  // namespace

// Keeps the next widget on the current row when `width` pixels still fit before the
// window's edge, else lets it start a new row (narrow panels wrap instead of clipping).
void same_line_if_fits(float width) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float x = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
  if (x + width <= right) ImGui::SameLine();
}
float checkbox_width(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
         ImGui::CalcTextSize(label).x;
}
float button_width(const char* label) {
  return ImGui::CalcTextSize(label).x + 2 * ImGui::GetStyle().FramePadding.x;
}

void point_panel(EditorState& state, const Engine& engine) {
  const LoadedSpace* shown = active_space(state);
  const int dims = shown ? space_dims(shown->view) : 2;
  // The fields show the current point after each synthesis (a click, a drag, a nudge), so
  // it can be read, copied or edited.
  if (state.synth.active && state.synth.calls != state.typed_shows_call) {
    state.typed_shows_call = state.synth.calls;
    state.typed_x = log_number(state.synth.at.x);
    state.typed_y = log_number(state.synth.at.y);
    if (state.synth.point.size() > 2) {
      state.typed_coords.clear();
      for (double c : state.synth.point) state.typed_coords.push_back(log_number(c));
    }
  }
  ImGui::PushItemWidth(80);
  bool enter = false;
  if (dims > 2) {  // one field per axis, so any point of the space can be typed
    state.typed_coords.resize(dims);
    for (int a = 0; a < dims; ++a) {
      if (a) ImGui::SameLine();
      ImGui::SetNextItemWidth(84);  // room for the 6 significant digits a click fills in
      enter |= ImGui::InputText(std::to_string(a + 1).c_str(), &state.typed_coords[a],
                                ImGuiInputTextFlags_EnterReturnsTrue);
    }
  } else {
    enter |= ImGui::InputText("x", &state.typed_x, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    enter |= ImGui::InputText("y", &state.typed_y, ImGuiInputTextFlags_EnterReturnsTrue);
  }
  ImGui::SameLine();
  if (ImGui::Button("Go") || enter) editor_synthesize_typed(state, engine);
  ImGui::SameLine();
  if (ImGui::InputInt("k", &state.options.neighbors_k)) {
    state.options.neighbors_k = std::clamp(state.options.neighbors_k, 1, 64);
    if (state.synth.active) {
      if (state.synth.point.size() > 2)
        editor_synthesize_point(state, engine, std::vector<double>(state.synth.point), true);
      else
        editor_synthesize_at(state, engine, state.synth.at, true);
    }
  }
  ImGui::PopItemWidth();
  if (dims <= 2) synthesis_point_text(state);  // else after the axis selectors, with room for d
  LoadedSpace* space = active_space(state);
  if (!space) return;
  PlotState& plot = space->plot;
  int mode = static_cast<int>(plot.color_mode);
  ImGui::SetNextItemWidth(110);
  if (ImGui::Combo("colour", &mode, "kind\0label\0quantity\0"))
    plot.color_mode = static_cast<ColorMode>(mode);
  if (plot.color_mode == ColorMode::Quantity && !space->view.quantities.empty()) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150);
    const char* current =
        plot.quantity >= 0 && plot.quantity < static_cast<int>(space->view.quantities.size())
            ? space->view.quantities[plot.quantity].name.c_str()
            : "choose";
    if (ImGui::BeginCombo("##quantity", current)) {
      for (size_t i = 0; i < space->view.quantities.size(); ++i)
        if (ImGui::Selectable((space->view.quantities[i].name +
                               (space->view.quantities[i].constant ? " (constant)" : ""))
                                  .c_str(),
                              plot.quantity == static_cast<int>(i)))
          plot.quantity = static_cast<int>(i);
      ImGui::EndCombo();
    }
  }
  same_line_if_fits(checkbox_width("dense"));
  ImGui::Checkbox("dense", &plot.show_dense);
  same_line_if_fits(checkbox_width("influence"));
  ImGui::Checkbox("influence", &plot.show_influence);
  same_line_if_fits(checkbox_width("directions"));
  ImGui::Checkbox("directions", &plot.show_directions);
  same_line_if_fits(button_width("Fit"));
  if (ImGui::Button("Fit")) plot.fitted = false;
  same_line_if_fits(checkbox_width("trails"));
  ImGui::Checkbox("trails", &state.options.show_trails);
  same_line_if_fits(checkbox_width("ghost"));
  ImGui::Checkbox("ghost", &state.options.show_ghost);
  same_line_if_fits(checkbox_width("follow"));
  ImGui::Checkbox("follow", &state.options.follow_root);
  if (state.preview.active) {
    same_line_if_fits(ImGui::CalcTextSize("clear preview").x +
                      2 * ImGui::GetStyle().FramePadding.x);
    if (ImGui::SmallButton("clear preview")) editor_clear_preview(state);
  }
  // d >= 3: a row of its own, since the rows above are full at the default layout.
  plot.axis_selectors_shown = plot_axes_selectable(space->view);
  if (plot.axis_selectors_shown) {
    const std::string items = axis_items(dims);
    int horizontal = plot.axes.horizontal, vertical = plot.axes.vertical;
    ImGui::SetNextItemWidth(70);
    if (ImGui::Combo("horizontal", &horizontal, items.c_str()))
      editor_set_plot_axes(state, plot_axes_with(plot.axes, false, horizontal, dims));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    if (ImGui::Combo("vertical", &vertical, items.c_str()))
      editor_set_plot_axes(state, plot_axes_with(plot.axes, true, vertical, dims));
    synthesis_point_text(state);
  }
}

}  // namespace manimo::ui
