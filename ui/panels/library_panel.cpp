// Library: the space switcher, the path field with recent items, and the loaded clips.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/actions/editor_actions.h"
#include "ui/panels/panels.h"

namespace manimo::ui {

void library_panel(EditorState& state, const Engine& engine) {
  ImGui::TextUnformatted("Spaces");
  if (state.spaces.empty()) ImGui::TextDisabled("none loaded");
  for (size_t i = 0; i < state.spaces.size(); ++i) {
    const SpaceView& v = state.spaces[i].view;
    char label[160];
    std::snprintf(label, sizeof label, "%s  (%zu points)##space%zu", v.name.c_str(),
                  v.points.size(), i);
    if (ImGui::RadioButton(label, state.active_space == static_cast<int>(i)) &&
        state.active_space != static_cast<int>(i)) {
      log_line(state.log, "space name=" + v.name);  // the user's switch
      editor_set_active_space(state, engine, static_cast<int>(i));
    }
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Open a space file, BVH files or a folder of BVH files");
  ImGui::SetNextItemWidth(-(button_width("Open") + button_width("Browse...") + 16));
  if (state.want_open_field) ImGui::SetKeyboardFocusHere();
  state.want_open_field = false;
  const bool enter =
      ImGui::InputText("##path", &state.library.path_input, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  // As the shell would have given it: "~/clips", a pasted path with quotes or a blank.
  if ((ImGui::Button("Open") || enter) && !typed_path(state.library.path_input).empty())
    editor_open_path(state, engine, typed_path(state.library.path_input));
  ImGui::SameLine();
  if (ImGui::Button("Browse...")) editor_show_open_dialog(state);
  if (!state.settings.recent.empty() && ImGui::BeginCombo("Recent", "choose...")) {
    for (const std::string& r : std::vector<std::string>(state.settings.recent))
      if (ImGui::Selectable(r.c_str())) state.library.path_input = r;
    ImGui::EndCombo();
  }
  ImGui::Separator();
  if (state.library.clips.empty())
    ImGui::TextDisabled("No clips loaded: open or drop BVH files or a folder to build a space");
  else
    ImGui::Text("Loaded clips: %zu", state.library.clips.size());
  // The next step first: building is what opening clips is for, not a row below a long table.
  if (!state.library.clips.empty()) {
    ImGui::SetNextItemWidth(140);
    ImGui::InputText("name", &state.build.name);
    ImGui::SameLine();
    if (ImGui::Button("Build space from these clips"))
      editor_start_build(state, engine, editor_library_build_request(state));
    ImGui::SameLine();
    if (ImGui::SmallButton("Clear")) state.library.clips.clear(), state.library.errors.clear();
  }
  if (!state.library.clips.empty() &&
      ImGui::BeginTable("clips", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                        ImVec2(0, 140))) {
    ImGui::TableSetupColumn("clip");
    ImGui::TableSetupColumn("frames");
    ImGui::TableSetupColumn("fps");
    ImGui::TableHeadersRow();
    for (const LoadedClip& c : state.library.clips) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(c.name.c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.file.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.frames);
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", c.fps);
    }
    ImGui::EndTable();
  }
  if (!state.library.errors.empty()) {
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "Load errors: %zu", state.library.errors.size());
    for (const std::string& e : state.library.errors) ImGui::TextWrapped("%s", e.c_str());
  }
}

void clips_panel(EditorState& state, const Engine& engine) {
  LoadedSpace* space = active_space(state);
  if (!space) {
    ImGui::TextDisabled("no space loaded");
    return;
  }
  SpaceView& v = space->view;
  ImGui::Text("%s: %zu clips, %d frames at %.0f fps", v.name.c_str(), v.clips.size(), v.frames,
              v.frame_time_s > 0 ? 1.0 / v.frame_time_s : 0.0);
  int included = 0;
  for (const ClipInfo& c : v.clips) included += c.included;
  if (ImGui::BeginTable("space_clips", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                        ImVec2(0, 180))) {
    ImGui::TableSetupColumn("use", ImGuiTableColumnFlags_WidthFixed, 30);
    ImGui::TableSetupColumn("clip");
    ImGui::TableSetupColumn("cycle frames");
    ImGui::TableSetupColumn("time warp");
    ImGui::TableHeadersRow();
    for (size_t i = 0; i < v.clips.size(); ++i) {
      ClipInfo& c = v.clips[i];
      ImGui::PushID(static_cast<int>(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Checkbox("##use", &c.included);
      ImGui::TableNextColumn();
      // Long names lose their middle, not their end: dataset-2_walk_001 and _005 stay apart.
      const std::string name = c.name + (c.reference ? " (reference)" : "");
      ImGui::TextUnformatted(elide_middle(name, ImGui::GetContentRegionAvail().x).c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s", name.c_str(), c.file.c_str());
      ImGui::TableNextColumn();
      if (c.period_s > 0)
        ImGui::Text("%d..%d of %d (%.2f s)", c.cycle_begin, c.cycle_end, c.source_frames,
                    c.period_s);
      else if (c.source_frames > 0)
        ImGui::Text("%d..%d of %d", c.cycle_begin, c.cycle_end, c.source_frames);
      else
        ImGui::Text("%d..%d", c.cycle_begin, c.cycle_end);
      ImGui::TableNextColumn();
      if (!c.warp.empty()) {
        std::vector<float> w(c.warp.begin(), c.warp.end());
        state.warp_plot_rect =
            plot_lines("##warp", w, static_cast<float>(c.cycle_begin),
                       static_cast<float>(std::max(c.cycle_end, c.cycle_begin + 1)), 0, 18);
      } else {
        ImGui::TextDisabled("-");
      }
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (state.preprocessing.job) {
    ImGui::TextDisabled("preprocessing...");
  } else if (ImGui::Button("Show preprocessing (cycle, time warp)")) {
    editor_inspect_preprocessing(state, engine);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Runs the engine's preprocessing on these clips: which source frames form the\n"
        "extracted cycle, and how each output frame samples its source (time warp).");
  ImGui::Text("%d of %zu clips included", included, v.clips.size());
  ImGui::SameLine();
  const bool running = state.build.job && build_job_running(*state.build.job);
  if (running) ImGui::BeginDisabled();
  if (ImGui::Button("Rebuild")) editor_start_build(state, engine, editor_rebuild_request(state));
  if (running) ImGui::EndDisabled();
}

}  // namespace manimo::ui
