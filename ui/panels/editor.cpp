#include "ui/panels/editor.h"

#include <imgui.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <random>

#include "ui/actions/editor_actions.h"
#include "ui/actions/scene_builder.h"
#include "ui/actions/target_actions.h"
#include "ui/model/target_gizmo.h"
#include "ui/panels/panels.h"
#include "ui/panels/plot_panel.h"
#include "ui/panels/shortcut_input.h"

namespace manimo::ui {

void editor_init(EditorState& state, const Settings& settings, bool log_to_stdout) {
  state.settings = settings;
  state.log.echo_stdout = log_to_stdout;
  state.options.neighbors_k = settings.neighbors_k;
  state.options.show_trails = settings.show_trails;
  state.options.show_ghost = settings.show_ghost;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout lives in settings.json, written atomically
  // Arrows and Space are the editor's shortcuts (nudge, frame step, play/pause); with
  // ImGui's keyboard navigation they also moved focus between widgets and Space pressed
  // whichever button had it, changing parameters the user never touched.
  io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
  if (!settings.imgui_layout.empty()) {
    ImGui::LoadIniSettingsFromMemory(settings.imgui_layout.c_str(), settings.imgui_layout.size());
    // The saved layout fits the window it was saved with; opened at another size (--width,
    // --height) the first frame lays the windows out afresh.
    state.layout_width = static_cast<float>(settings.window_width);
    state.layout_height = static_cast<float>(settings.window_height);
  }
}

Settings editor_settings_for_save(EditorState& state, int window_width, int window_height) {
  Settings s = state.settings;
  if (window_width > 0 && window_height > 0)
    s.window_width = window_width, s.window_height = window_height;
  if (ImGui::GetCurrentContext()) {
    size_t size = 0;
    const char* ini = ImGui::SaveIniSettingsToMemory(&size);
    s.imgui_layout.assign(ini, size);
  }
  s.neighbors_k = state.options.neighbors_k;
  s.show_trails = state.options.show_trails;
  s.show_ghost = state.options.show_ghost;
  return s;
}

namespace {

// The default layout (first run): plot top-left, skeleton view top-right, tools below the
// plot, playback below the view, status bar at the bottom.
struct Layout {
  ImVec2 plot_pos, plot_size, view_pos, view_size, tools_pos, tools_size, time_pos, time_size,
      status_pos, status_size;
};

Layout default_layout(ImVec2 display, float menu_h) {
  Layout l;
  // A small window gives the plot more of its width, so its control rows wrap less, and at
  // least 455 px of height (300 px of canvas under five rows of controls), the tools keeping
  // at least 100 px (they scroll) and the playback controls at least 80 px.
  const float status_h = 26,
              left_w = std::floor(std::max(display.x * 0.45f, std::min(display.x * 0.6f, 480.0f)));
  const float body_h = display.y - menu_h - status_h;
  const float top_h = std::floor(std::max(body_h * 0.62f, std::min(body_h - 100.0f, 455.0f)));
  const float view_h = std::floor(std::min(top_h + body_h * 0.16f, body_h - 80.0f));
  l.plot_pos = {0, menu_h}, l.plot_size = {left_w, top_h};
  l.view_pos = {left_w, menu_h}, l.view_size = {display.x - left_w, view_h};
  l.tools_pos = {0, menu_h + top_h}, l.tools_size = {left_w, body_h - top_h};
  l.time_pos = {left_w, menu_h + l.view_size.y},
  l.time_size = {display.x - left_w, body_h - l.view_size.y};
  l.status_pos = {0, display.y - status_h}, l.status_size = {display.x, status_h};
  return l;
}

void place(ImVec2 pos, ImVec2 size, bool relayout) {
  const ImGuiCond cond = relayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(pos, cond);
  ImGui::SetNextWindowSize(size, cond);
}

std::string screenshot_name(const EditorState& state) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  const std::string name = std::string("manimo-") + stamp + ".png";
  return editor_output_path(state, name);
}

// First sight of a space: colour by label when labels group the clips, by the first
// measured quantity when every clip has its own label (the grabs: one per target); and
// show its first source clip so the skeleton view is not empty.
void on_space_shown(EditorState& state, const Engine& engine) {
  LoadedSpace* space = active_space(state);
  if (!space) return;
  PlotState& plot = space->plot;
  if (!plot.configured) {
    plot.configured = true;
    int clips = 0;
    for (const PlotPoint& p : space->view.points) clips += p.kind == PointKind::SourceClip;
    const bool labels_group =
        !space->view.labels.empty() && static_cast<int>(space->view.labels.size()) < clips;
    if (!labels_group)
      plot.color_mode = space->view.quantities.empty() ? ColorMode::Kind : ColorMode::Quantity;
  }
  if (state.options.preview_on_open && !space->default_preview_done && !state.synth.active &&
      !state.preview.active) {
    space->default_preview_done = true;
    for (size_t i = 0; i < space->view.points.size(); ++i)
      if (space->view.points[i].kind == PointKind::SourceClip) {
        if (engine.sample_motion)
          editor_preview_sample(state, engine, static_cast<int>(i), /*user_action=*/false);
        break;
      }
  }
}

void apply_shortcuts(EditorState& state, const Engine& engine) {
  const ShortcutActions a = read_shortcuts(state.keys, state.plot_focused);
  // The file dialog's keys are its own (Enter, Escape, typing); only F12 still acts.
  if (state.file_dialog.visible) {
    if (a.fired(Command::Screenshot)) editor_run_command(state, engine, Command::Screenshot);
    return;
  }
  for (int c = 0; c < kCommandCount; ++c)
    if (a.run[c]) editor_run_command(state, engine, static_cast<Command>(c));
  if (a.frame_step) playback_step(state.playback, a.frame_step);
  if ((a.nudge_x != 0 || a.nudge_y != 0) && state.synth.active) {
    if (const LoadedSpace* space = active_space(state)) {
      const double unit = 1.0 / space->plot.view.pixels_per_unit;
      editor_synthesize_at(
          state, engine, {state.synth.at.x + a.nudge_x * unit, state.synth.at.y + a.nudge_y * unit},
          true);
    }
  }
}

// A menu item for a command of the shortcut table: its label and keys come from the table.
void command_item(EditorState& state, const Engine& engine, Command command, bool enabled = true) {
  const Shortcut* s = shortcut_for(command);
  if (s && ImGui::MenuItem(s->menu, s->keys, false, enabled))
    editor_run_command(state, engine, command);
}

// Asks before Ctrl+E (or the menu) overwrites an existing file.
void overwrite_dialog(EditorState& state, const Engine& engine) {
  if (state.exporting.overwrite_pending.empty()) return;
  if (!ImGui::IsPopupOpen("Overwrite file?")) ImGui::OpenPopup("Overwrite file?");
  if (ImGui::BeginPopupModal("Overwrite file?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s already exists.", state.exporting.overwrite_pending.c_str());
    if (ImGui::Button("Overwrite")) {
      editor_confirm_overwrite(state, engine, true);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      editor_confirm_overwrite(state, engine, false);
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void menu_bar(EditorState& state, const Engine& engine) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    command_item(state, engine, Command::OpenSpace);
    command_item(state, engine, Command::SaveSpace, active_space(state) != nullptr);
    if (ImGui::MenuItem("Save space as...", nullptr, false, active_space(state) != nullptr))
      editor_show_save_dialog(state);
    command_item(state, engine, Command::ExportBvh, state.synth.active);
    command_item(state, engine, Command::Screenshot);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) state.want_quit = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Trails", nullptr, &state.options.show_trails);
    ImGui::MenuItem("Preview as ghost", nullptr, &state.options.show_ghost);
    ImGui::MenuItem("Preview side by side", nullptr, &state.options.side_by_side);
    ImGui::MenuItem("Follow root", nullptr, &state.options.follow_root);
    ImGui::MenuItem("Plot legend", nullptr, &state.options.show_legend);
    command_item(state, engine, Command::FrameCharacter);
    command_item(state, engine, Command::ResetView);
    command_item(state, engine, Command::ViewFront);
    command_item(state, engine, Command::ViewSide);
    command_item(state, engine, Command::ViewTop);
    command_item(state, engine, Command::PinPoint, state.synth.active);
    if (LoadedSpace* s = active_space(state)) {
      ImGui::MenuItem("Regions of influence", nullptr, &s->plot.show_influence);
      if (ImGui::MenuItem("Fit plot to data")) s->plot.fitted = false;
    }
    ImGui::MenuItem(shortcut_for(Command::ToggleHelp)->menu, shortcut_keys(Command::ToggleHelp),
                    &state.options.show_help);
    ImGui::EndMenu();
  }
  // The space switcher, always visible.
  for (size_t i = 0; i < state.spaces.size(); ++i) {
    const bool selected = state.active_space == static_cast<int>(i);
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::MenuItem(state.spaces[i].view.name.c_str(), nullptr, selected) && !selected) {
      log_line(state.log, "space name=" + state.spaces[i].view.name);  // the user's switch
      editor_set_active_space(state, engine, static_cast<int>(i));
    }
    ImGui::PopID();
  }
  ImGui::EndMainMenuBar();
}

// The wrist target's gizmo: a press on its marker drags the target in the plane facing the
// camera, re-solving as it moves (instead of turning the view); while playback is paused the
// marker's window position goes to the log when it moves (`gizmo x=.. y=..`, for scripts).
// True while it is being dragged.
bool target_gizmo(EditorState& state, const Engine& engine, const render::ViewportImage& viewport,
                  ImVec2 p0) {
  TargetState& t = state.target;
  double gx = 0, gy = 0;
  const bool shown = t.enabled && t.solved && gizmo_pixel_of(viewport, t.world, gx, gy);
  if (!shown) {
    t.gizmo_dragging = false;
    return false;
  }
  const ImGuiIO& io = ImGui::GetIO();
  const double sx = p0.x + gx, sy = p0.y + gy;
  if (!state.playback.playing && (!t.gizmo_logged || std::abs(sx - t.gizmo_screen[0]) >= 1 ||
                                  std::abs(sy - t.gizmo_screen[1]) >= 1)) {
    log_line(state.log, "gizmo x=" + std::to_string(static_cast<int>(std::lround(sx))) +
                            " y=" + std::to_string(static_cast<int>(std::lround(sy))));
    t.gizmo_logged = true;
  }
  t.gizmo_screen = {sx, sy};
  if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyShift &&
      std::hypot(io.MousePos.x - sx, io.MousePos.y - sy) <= kGizmoPickPx)
    t.gizmo_dragging = true;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) t.gizmo_dragging = false;
  if (t.gizmo_dragging && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    const double bx = io.MousePos.x - p0.x, by = io.MousePos.y - p0.y;
    const std::array<double, 3> move = body_move_of(
        gizmo_world_move(viewport, t.world, bx - io.MouseDelta.x, by - io.MouseDelta.y, bx, by),
        t.body_x_world, t.body_z_world);
    for (int a = 0; a < 3; ++a) t.value[a] += move[a];
    editor_solve_target(state, engine);
  }
  return t.gizmo_dragging;
}

void viewport_window(EditorState& state, const Engine& engine,
                     const render::ViewportImage& viewport, render::ViewRequest& req) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  // No background fill: the image (or the placeholder) covers the content, and the strips
  // it leaves on the frame a resize takes effect get the background below. On a software
  // rasteriser the fill under the image was a blended pass over every pixel of the view.
  const bool open = ImGui::Begin("Skeleton", nullptr,
                                 ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                                     ImGuiWindowFlags_NoBackground);
  ImGui::PopStyleVar();
  if (open) {
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 size(std::max(avail.x, 16.0f), std::max(avail.y, 16.0f));
    req.width_px = static_cast<int>(size.x), req.height_px = static_cast<int>(size.y);
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    req.x = p0.x, req.y = p0.y;
    ImGui::InvisibleButton("viewport", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const ImGuiIO& io = ImGui::GetIO();
    render::CameraInput& cam = req.camera;
    // Not on the frame the press starts: the cursor's move onto the view (a fast move and
    // press land in one frame, at a low frame rate always) is not a drag and turned the
    // view top-down.
    const bool gizmo = target_gizmo(state, engine, viewport, p0);
    if (!gizmo && ImGui::IsItemActive() && !ImGui::IsItemActivated()) {
      const bool pan = ImGui::IsMouseDown(ImGuiMouseButton_Middle) ||
                       ImGui::IsMouseDown(ImGuiMouseButton_Right) ||
                       (ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.KeyShift);
      if (pan)
        cam.pan_dx_px = io.MouseDelta.x, cam.pan_dy_px = io.MouseDelta.y;
      else if (ImGui::IsMouseDown(ImGuiMouseButton_Left))
        cam.orbit_dx_px = io.MouseDelta.x, cam.orbit_dy_px = io.MouseDelta.y;
    }
    if (ImGui::IsItemHovered()) cam.zoom_steps = io.MouseWheel;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (state.view_draw) {
      // Drawn this frame at this size, so it covers the whole view.
      dl->PushClipRect(
          p0,
          ImVec2(p0.x + static_cast<float>(req.width_px), p0.y + static_cast<float>(req.height_px)),
          true);
      dl->AddCallback(state.view_draw, state.view_draw_data);
      dl->PopClipRect();
      dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
    } else if (viewport.texture_id) {
      // Shown at the size render/ reports (the requested one from the frame it was resized).
      const ImVec2 p1(p0.x + static_cast<float>(viewport.width_px),
                      p0.y + static_cast<float>(viewport.height_px));
      const ImVec2 end(p0.x + size.x, p0.y + size.y);
      const ImU32 background = ImGui::GetColorU32(ImGuiCol_WindowBg);
      if (p1.x < end.x) dl->AddRectFilled(ImVec2(p1.x, p0.y), end, background);
      if (p1.y < end.y)
        dl->AddRectFilled(ImVec2(p0.x, p1.y), ImVec2(std::min(p1.x, end.x), end.y), background);
      if (state.opaque_image_begin) dl->AddCallback(state.opaque_image_begin, nullptr);
      dl->AddImage(reinterpret_cast<ImTextureID>(viewport.texture_id), p0, p1,
                   ImVec2(viewport.uv0[0], viewport.uv0[1]),
                   ImVec2(viewport.uv1[0], viewport.uv1[1]));
      if (state.opaque_image_begin) dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
    } else {
      dl->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(40, 42, 48, 255));
    }
    // The hint stays over the opening preview: it is what a first start shows.
    const bool strip = state.strip.active && !state.strip.motions.empty();
    if (!strip && !state.synth.active && (!state.preview.active || state.preview.is_default))
      dl->AddText(
          ImVec2(p0.x + 10, p0.y + 10), IM_COL32(220, 220, 220, 200),
          "Left-click in the plot to synthesise a motion; right-click a sample to preview it.");
    if (strip)
      dl->AddText(ImVec2(p0.x + 10, p0.y + size.y - 20), IM_COL32(255, 190, 110, 230),
                  ("strip: " + std::to_string(state.strip.motions.size()) +
                   " motions along the line, first on the left")
                      .c_str());
    else if (state.preview.active)
      if (const LoadedSpace* s = active_space(state))
        if (state.preview.point >= 0 &&
            state.preview.point < static_cast<int>(s->view.point_names.size()))
          dl->AddText(ImVec2(p0.x + 10, p0.y + size.y - 20), IM_COL32(120, 255, 170, 230),
                      ("preview: " + s->view.point_names[state.preview.point]).c_str());
  }
  ImGui::End();
}

}  // namespace

void editor_run_command(EditorState& state, const Engine& engine, Command command) {
  switch (command) {
    case Command::None:
    case Command::StepFrame:
      break;
    case Command::TogglePlay:
      state.playback.playing = !state.playback.playing;
      break;
    case Command::FrameCharacter:
      state.want_frame_character = true;
      break;
    case Command::ResetView:
      state.want_reset_view = true;
      break;
    case Command::ViewFront:
      editor_view_preset(state, render::ViewPreset::Front);
      break;
    case Command::ViewSide:
      editor_view_preset(state, render::ViewPreset::Side);
      break;
    case Command::ViewTop:
      editor_view_preset(state, render::ViewPreset::Top);
      break;
    case Command::PinPoint:
      editor_pin_current(state);
      break;
    case Command::OpenSpace:
      editor_show_open_dialog(state);
      break;
    case Command::SaveSpace: {
      const LoadedSpace* space = active_space(state);
      editor_save_space(
          state, engine,
          space && !space->view.file.empty() ? space->view.file : state.exporting.space_path);
      break;
    }
    case Command::ExportBvh: {
      const std::string path = editor_output_path(state, state.exporting.path);
      std::error_code ec;
      if (state.synth.active && !path.empty() && std::filesystem::exists(path, ec))
        state.exporting.overwrite_pending = path;  // overwrite_dialog asks first
      else
        editor_export_current(state, engine, path);
      break;
    }
    case Command::Screenshot:
      state.want_screenshot_path = screenshot_name(state);
      break;
    case Command::ToggleHelp:
      state.options.show_help = !state.options.show_help;
      break;
  }
}

void editor_confirm_overwrite(EditorState& state, const Engine& engine, bool overwrite) {
  const std::string path = state.exporting.overwrite_pending;
  state.exporting.overwrite_pending.clear();
  if (path.empty()) return;
  if (overwrite)
    editor_export_current(state, engine, path);
  else
    editor_status(state, "not exported: " + path + " was kept");
}

SceneRequest editor_frame(EditorState& state, const Engine& engine,
                          const render::ViewportImage& viewport, double dt_s) {
  SceneRequest req;
  editor_poll_build(state, engine);
  editor_poll_live(state, engine);
  editor_poll_preprocessing(state);
  on_space_shown(state, engine);
  playback_advance(state.playback, dt_s);

  const ImVec2 display = ImGui::GetIO().DisplaySize;
  menu_bar(state, engine);
  const float menu_h = ImGui::GetFrameHeight();
  const Layout l = default_layout(display, menu_h);
  // First frame: the saved layout (or the default); after a window resize: the default again.
  const bool relayout = state.layout_width > 0 &&
                        (display.x != state.layout_width || display.y != state.layout_height);
  state.layout_width = display.x, state.layout_height = display.y;

  place(l.plot_pos, l.plot_size, relayout);
  if (ImGui::Begin("Semantic space", nullptr,
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    point_panel(state, engine);
    target_panel(state, engine);
    plot_panel(state, engine);
  }
  ImGui::End();

  place(l.view_pos, l.view_size, relayout);
  viewport_window(state, engine, viewport, req.view);

  place(l.tools_pos, l.tools_size, relayout);
  if (ImGui::Begin("Tools")) {
    if (ImGui::BeginTabBar("tools_tabs")) {
      if (ImGui::BeginTabItem("Library", nullptr,
                              state.want_open_field ? ImGuiTabItemFlags_SetSelected : 0)) {
        library_panel(state, engine);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Clips")) {
        clips_panel(state, engine);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Build")) {
        build_panel(state, engine);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Export")) {
        export_panel(state, engine);
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  ImGui::End();

  place(l.time_pos, l.time_size, relayout);
  if (ImGui::Begin("Playback")) timeline_panel(state);
  ImGui::End();

  ImGui::SetNextWindowPos(l.status_pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(l.status_size, ImGuiCond_Always);
  if (ImGui::Begin("##status", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus))
    status_bar(state);
  ImGui::End();

  help_overlay(state);
  overwrite_dialog(state, engine);
  file_dialog(state.file_dialog);
  editor_take_file_choice(state, engine);
  apply_shortcuts(state, engine);

  fill_scene(state, req.view);
  req.view.camera_mode =
      state.options.follow_root ? render::CameraMode::FollowRoot : render::CameraMode::Free;
  req.view.camera.frame_requested = state.want_frame_character;
  req.view.camera.reset_requested = state.want_reset_view;
  req.view.camera.preset = state.want_view_preset;
  req.screenshot_path = state.want_screenshot_path;
  req.quit = state.want_quit;
  state.want_frame_character = state.want_reset_view = false;
  state.want_view_preset = render::ViewPreset::None;
  state.want_screenshot_path.clear();
  // After every panel and shortcut had its say about pins; not while a text field is being
  // typed in (a pin being renamed), so there is no fsync per keystroke.
  if (!ImGui::GetIO().WantTextInput) editor_save_pins(state);
  return req;
}

void editor_open_paths(EditorState& state, const Engine& engine,
                       const std::vector<std::string>& paths) {
  for (const std::string& p : paths) editor_open_path(state, engine, p);
}

void editor_add_space(EditorState& state, SpaceView space, bool activate) {
  LoadedSpace loaded;
  loaded.view = std::move(space);
  state.spaces.push_back(std::move(loaded));
  if (activate || state.active_space < 0) {
    state.active_space = static_cast<int>(state.spaces.size()) - 1;
    state.synth = SynthesisState{};
    state.preview = PreviewState{};
    state.want_reset_view = true;
  }
}

void editor_report_screenshot(EditorState& state, const std::string& path, const Status& written) {
  if (!written) {
    editor_error(state, written.error());
    return;
  }
  log_screenshot(state.log, path);
  editor_status(state, "wrote " + path);
}

SpaceView make_benchmark_space(int points, std::uint64_t seed) {
  SpaceView v;
  v.name = "benchmark";
  v.labels = {"a", "b", "c"};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  QuantityColumn q;
  q.name = "radius";
  for (int i = 0; i < points; ++i) {
    PlotPoint p;
    p.x = g(rng), p.y = g(rng);
    p.kind = i < 12 ? PointKind::SourceClip : PointKind::DenseSample;
    p.label = i % 3;
    v.points.push_back(p);
    v.point_names.push_back((i < 12 ? "clip" : "sample") + std::to_string(i));
    q.values.push_back(std::hypot(p.x, p.y));
  }
  v.quantities.push_back(std::move(q));
  return v;
}

}  // namespace manimo::ui
