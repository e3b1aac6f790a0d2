// The panels drawn headless: the small line plots have a size, and the keyboard reaches the
// editor's shortcuts, never a widget the user did not touch.
#include <doctest/doctest.h>
#include <imgui_internal.h>

#include <algorithm>
#include <chrono>

#include "fake_engine.h"
#include "render/camera.h"
#include "test_support.h"
#include "ui/panels/panels.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

namespace {
// The fake engine with equal weights on its two neighbours.
struct SynthEngine {
  FakeEngine fake;
  Engine engine;
  SynthEngine() {
    fake.weights = {0.5, 0.5};
    engine = fake.hooks();
  }
};

SpaceView small_space() {
  SpaceView v;
  v.name = "walks";
  v.frames = 20;
  const double xy[4][2] = {{-1, -1}, {1, -1}, {0, 1}, {0, 0}};
  for (int i = 0; i < 4; ++i) {
    v.points.push_back({xy[i][0], xy[i][1], PointKind::SourceClip, -1});
    v.point_names.push_back("clip" + std::to_string(i));
  }
  v.residual_variance = {0.4, 0.1, 0.05, 0.04, 0.03};
  for (int i = 0; i < 3; ++i) {
    ClipInfo c;
    c.name = "clip" + std::to_string(i);
    c.source_frames = 60, c.cycle_begin = 5, c.cycle_end = 45;
    for (int f = 0; f < 20; ++f) c.warp.push_back(5 + 2.0 * f);
    v.clips.push_back(c);
  }
  return v;
}

// One frame with `panel` drawn alone in a 500 x 600 window.
template <class Panel>
void draw_alone(Panel panel) {
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(500, 600));
  ImGui::Begin("panel");
  panel();
  ImGui::End();
  ImGui::Render();
}

// The box of every vertex drawn in ImGui's line-plot colour last frame: the curves of the
// panel's PlotLines, whatever the widget's own rectangle says.
ScreenRect plotted_lines_extent() {
  const ImU32 colour = ImGui::GetColorU32(ImGuiCol_PlotLines) & ~IM_COL32_A_MASK;
  ScreenRect r{1e9, 1e9, -1e9, -1e9};
  const ImDrawData* data = ImGui::GetDrawData();
  for (int l = 0; data && l < data->CmdListsCount; ++l)
    for (const ImDrawVert& v : data->CmdLists[l]->VtxBuffer)
      if ((v.col & ~IM_COL32_A_MASK) == colour && (v.col & IM_COL32_A_MASK) != 0) {
        r.x0 = std::min<double>(r.x0, v.pos.x), r.y0 = std::min<double>(r.y0, v.pos.y);
        r.x1 = std::max<double>(r.x1, v.pos.x), r.y1 = std::max<double>(r.y1, v.pos.y);
      }
  return r;
}
}  // namespace

TEST_CASE("the residual-variance and time-warp plots are drawn with a width and a height") {
  HeadlessImGui imgui;
  SynthEngine synth;
  const Engine& engine = synth.engine;
  EditorState state;
  editor_add_space(state, small_space(), true);
  // Residual variance falls 0.4 -> 0.03 over five dimensions: a curve across most of the
  // 500 px panel, falling through most of its 80 px height.
  draw_alone([&] { build_panel(state, engine); });
  const ScreenRect rv = plotted_lines_extent();
  CHECK(rv.width() > 300);
  CHECK(rv.height() >= 50);
  // Each clip's warp rises from frame 5 to 43: a curve in its table cell, 18 px tall.
  draw_alone([&] { clips_panel(state, engine); });
  const ScreenRect warp = plotted_lines_extent();
  CHECK(warp.width() > 40);
  CHECK(warp.height() >= 10);
}

TEST_CASE("after Go, arrows over the plot and Space play/pause; k stays as it was") {
  HeadlessImGui imgui;
  ImGui::GetIO().ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;  // as the GLFW window had it
  SynthEngine synth;
  const Engine& engine = synth.engine;
  EditorState state;
  editor_init(state, Settings{}, false);
  state.options.preview_on_open = false;
  editor_add_space(state, small_space(), true);
  settle(state, engine);
  state.typed_x = "0.2", state.typed_y = "0.1";
  // The Go button: the first button of the plot window, found by its label's position.
  ImGuiWindow* window = ImGui::FindWindowByName("Semantic space");
  REQUIRE(window != nullptr);
  bool clicked = false;
  for (float y = window->Pos.y + 20; y < window->Pos.y + 60 && !clicked; y += 4)
    for (float x = window->Pos.x; x < window->Pos.x + 300 && !clicked; x += 6) {
      mouse_at(x, y);
      editor_step(state, engine);
      if (ImGui::GetHoveredID() == window->GetID("Go")) {
        click(state, engine, {x, y}, ImGuiMouseButton_Left);
        clicked = true;
      }
    }
  REQUIRE(clicked);
  REQUIRE(state.synth.active);
  const int k = state.options.neighbors_k;
  const Vec2d at = state.synth.at;
  const double ppu = active_space(state)->plot.view.pixels_per_unit;
  mouse_at(screen_of(state, {0.5, -0.5}).x, screen_of(state, {0.5, -0.5}).y);
  editor_step(state, engine);
  for (int i = 0; i < 3; ++i) {
    editor_step(state, engine, {kKeyRight});
    editor_step(state, engine);
  }
  CHECK(state.synth.at.x == doctest::Approx(at.x + 3 / ppu));  // the arrows nudged the point
  const bool playing = state.playback.playing;
  editor_step(state, engine, {kKeySpace});
  editor_step(state, engine);
  CHECK(state.playback.playing != playing);
  CHECK(state.options.neighbors_k == k);
  CHECK((ImGui::GetIO().ConfigFlags & ImGuiConfigFlags_NavEnableKeyboard) == 0);
}

TEST_CASE("the status bar names the space shown, not the one loaded last") {
  EditorState state;
  SpaceView a = small_space(), b = small_space();
  a.name = "grabs", b.name = "walks";
  b.file = "/tmp/walks.space";
  editor_add_space(state, a, true);
  editor_add_space(state, b, false);  // loaded in the background
  editor_status(state, "opened walks: 4 samples in 0.10 s");
  CHECK(status_text(state).rfind("showing grabs  |  ", 0) == 0);
  SynthEngine synth;
  const Engine& engine = synth.engine;
  editor_set_active_space(state, engine, 1);
  CHECK(status_text(state).rfind("showing walks (/tmp/walks.space)", 0) == 0);
}

TEST_CASE("Enter in the path field opens the path typed") {
  HeadlessImGui imgui;
  constexpr int kKeyEnter = 257;  // GLFW_KEY_ENTER
  ImGui::GetIO().KeyMap[ImGuiKey_Enter] = kKeyEnter;
  SynthEngine synth;
  Engine engine = synth.engine;
  std::vector<std::string> opened;
  engine.open_space = [&](const std::string& path) -> Result<SpaceView> {
    opened.push_back(path);
    return Error{path + ": not a Manimo space file (bad magic)"};
  };
  EditorState state;
  editor_init(state, Settings{}, false);
  // Windows appearing take the focus, which would drop the field's focus request: the
  // editor has been open a while when the user presses Ctrl+O.
  editor_step(state, engine);
  editor_step(state, engine);
  state.want_open_field = true;  // Ctrl+O: the Library tab with its path field focused
  // The tab is selected, drawn and its field focused over the next few frames.
  for (int i = 0; i < 6 && !ImGui::GetIO().WantTextInput; ++i) editor_step(state, engine);
  REQUIRE(ImGui::GetIO().WantTextInput);
  for (char c : std::string("x.space")) ImGui::GetIO().AddInputCharacter(c);
  editor_step(state, engine);
  CHECK(state.library.path_input == "x.space");
  editor_step(state, engine, {kKeyEnter});
  REQUIRE(opened.size() == 1);
  CHECK(opened[0] == "x.space");
}

TEST_CASE("after a click in the plot the x/y fields show the point synthesised") {
  HeadlessImGui imgui;
  SynthEngine synth;
  const Engine& engine = synth.engine;
  EditorState state;
  state.options.preview_on_open = false;
  editor_add_space(state, small_space(), true);
  settle(state, engine);
  click(state, engine, screen_of(state, {0.3, -0.4}), ImGuiMouseButton_Left);
  REQUIRE(state.synth.active);
  editor_step(state, engine);
  CHECK(state.typed_x == log_number(state.synth.at.x));
  CHECK(state.typed_y == log_number(state.synth.at.y));
}

TEST_CASE("long clip names lose their middle, so their distinct ends stay readable") {
  HeadlessImGui imgui;
  ImGui::NewFrame();
  const float w = ImGui::CalcTextSize("dataset-2_walk_0").x;
  const std::string a = elide_middle("dataset-2_walk_normal_001", w),
                    b = elide_middle("dataset-2_walk_normal_005", w);
  CHECK(a != b);
  CHECK(a.find("...") != std::string::npos);
  CHECK(a.back() == '1');
  CHECK(b.back() == '5');
  CHECK(ImGui::CalcTextSize(a.c_str()).x <= w);
  CHECK(elide_middle("short", 1000) == "short");
  ImGui::Render();
}

TEST_CASE("in an 800 x 600 window the plot is at least 300 px tall and inside the window") {
  HeadlessImGui imgui(800, 600);
  SynthEngine synth;
  const Engine& engine = synth.engine;
  EditorState state;
  editor_add_space(state, small_space(), true);
  const ScreenRect r = settle(state, engine);
  CHECK(r.height() >= 300);
  CHECK(r.width() >= 300);
  CHECK(r.y1 <= 600 - 26);  // above the status bar
  // With a synthesis its "at (x, y)" text takes a row of its own: still 300 px.
  click(state, engine, screen_of(state, {0.2, 0.1}), ImGuiMouseButton_Left);
  REQUIRE(state.synth.active);
  editor_step(state, engine);
  CHECK(active_space(state)->plot.last_rect.height() >= 300);
}

TEST_CASE("50 px of drag in the view turns it 50 px worth, however fast the cursor got there") {
  HeadlessImGui imgui;
  SynthEngine synth;
  const Engine& engine = synth.engine;
  EditorState state;
  editor_add_space(state, small_space(), true);
  settle(state, engine);
  render::OrbitCamera cam;
  const float pitch0 = cam.pitch_rad;
  // The cursor comes from the far corner onto the view and presses in the same frame (a
  // quick move and click, or any at a low frame rate), then drags 50 px down.
  mouse_at(5, 5);
  editor_step(state, engine);
  mouse_at(900, 250);
  mouse_button(ImGuiMouseButton_Left, true);
  float dragged_px = 0;
  for (int i = 0; i <= 10; ++i) {
    if (i > 0) mouse_at(900, 250 + 5 * i);
    const SceneRequest req = editor_step(state, engine);
    dragged_px += req.view.camera.orbit_dy_px;
    render::ViewRequest only_orbit;
    only_orbit.camera.orbit_dx_px = req.view.camera.orbit_dx_px;
    only_orbit.camera.orbit_dy_px = req.view.camera.orbit_dy_px;
    render::camera_apply(cam, only_orbit);
  }
  mouse_button(ImGuiMouseButton_Left, false);
  editor_step(state, engine);
  CHECK(dragged_px == doctest::Approx(50));
  CHECK(cam.pitch_rad - pitch0 == doctest::Approx(50 * cam.orbit_rad_per_px));
  CHECK(cam.pitch_rad < 0.6f);  // about 29 degrees down: far from top-down (1.5)
}

TEST_CASE("at 800 x 600 a build's progress bar shows its stage, and its text fits the bar") {
  HeadlessImGui imgui(800, 600);
  SynthEngine synth;
  Engine engine = synth.engine;
  Gate gate;
  engine.build_space = [&gate](const BuildRequest&, const BuildProgressFn& progress,
                               const std::atomic<bool>&) -> Result<SpaceView> {
    progress(0.63, "ISOMAP of the dense samples");
    gate.opened.wait();
    return Error{"stopped by the test"};
  };
  EditorState state;
  editor_add_space(state, small_space(), true);
  settle(state, engine);
  BuildRequest request;
  request.name = "dataset-2_walk_bandai_all_styles";
  request.files = {"a.bvh", "b.bvh", "c.bvh"};
  REQUIRE(editor_start_build(state, engine, request));
  // Until the worker has reported (up to 10 s): 2000 yields were not always enough for it to
  // be scheduled on a loaded machine (the suite under ASan with -j2 failed here once in a while).
  for (int i = 0; i < 10000 && state.build.job->progress.load() < 0.6; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(state.build.job->progress.load() >= 0.6);
  editor_step(state, engine);
  editor_step(state, engine);
  CHECK(state.progress_text == "63%  ISOMAP of the dense samples");
  const ScreenRect bar = state.progress_rect;
  const float text_w = ImGui::CalcTextSize(state.progress_text.c_str()).x;
  CHECK(bar.width() >= text_w + 2 * ImGui::GetStyle().FramePadding.x);
  CHECK(bar.x0 >= 0);
  CHECK(bar.x1 <= 800);
  CHECK(bar.y1 <= 600);
  CHECK(bar.height() >= ImGui::GetTextLineHeight());
  // A stage too long for the bar loses its middle, not its ends.
  const std::string shown = progress_overlay(0.5, std::string(200, 'x') + " end", 200);
  CHECK(shown.rfind("50%  xx", 0) == 0);
  CHECK(shown.size() > 10);
  CHECK(shown.find("...") != std::string::npos);
  CHECK(shown.substr(shown.size() - 3) == "end");
  CHECK(ImGui::CalcTextSize(shown.c_str()).x <= 200);
  gate.open();
  editor_cancel_build(state);
  step_until_built(state, engine);
}

namespace {
// How far the items of `window` (its widgets, not its child windows) reach past its visible
// area last frame, right and down, in pixels (0 when everything is inside).
struct Overflow {
  float right = 0, down = 0;
};
Overflow overflow_of(const char* name) {
  const ImGuiWindow* w = ImGui::FindWindowByName(name);
  REQUIRE_MESSAGE(w != nullptr, "no window named " << name);
  return {std::max(0.0f, w->DC.CursorMaxPos.x - w->InnerClipRect.Max.x),
          std::max(0.0f, w->DC.CursorMaxPos.y - w->InnerClipRect.Max.y)};
}

// Clicks the tab labelled `label` of the first tab bar (the Tools window's).
void click_tab(EditorState& state, const Engine& engine, const char* label) {
  ImGuiTabBar* bar = ImGui::GetCurrentContext()->TabBars.GetByIndex(0);
  REQUIRE(bar != nullptr);
  for (const ImGuiTabItem& tab : bar->Tabs)
    if (std::string(bar->GetTabName(&tab)) == label) {
      click(state, engine,
            {bar->BarRect.Min.x + tab.Offset + tab.Width / 2, bar->BarRect.GetCenter().y},
            ImGuiMouseButton_Left);
      return;
    }
  FAIL("no tab " << label);
}
}  // namespace

TEST_CASE("at 800 x 600 no window cuts its controls: playback, plot, status and every tool tab") {
  HeadlessImGui imgui(800, 600);
  SynthEngine synth;
  const Engine& engine = synth.engine;
  EditorState state;
  state.options.preview_on_open = false;
  // A long export folder (the Export tab shows its whole path).
  state.settings.export_dir = "/home/animator/projects/a-rather-long-project-name/exports/walks";
  SpaceView v = small_space();
  v.labels = {"walk"};
  QuantityColumn speed;
  speed.name = "root speed", speed.unit = "cm/s", speed.values = {1, 2, 3, 4};
  v.quantities.push_back(speed);
  editor_add_space(state, v, true);
  settle(state, engine);
  click(state, engine, screen_of(state, {0.2, 0.1}), ImGuiMouseButton_Left);
  REQUIRE(state.synth.active);
  editor_step(state, engine);
  // The fixed windows, down and right; the tools scroll down, so only rightwards. (The
  // skeleton view is a picture that fills its window to the border: no controls to cut.)
  for (const std::string name : {"Playback", "Semantic space", "##status"}) {
    CAPTURE(name);
    const Overflow o = overflow_of(name.c_str());
    CHECK(o.right == 0);
    CHECK(o.down == 0);
  }
  for (const std::string tab : {"Library", "Clips", "Build", "Export"}) {
    CAPTURE(tab);
    click_tab(state, engine, tab.c_str());
    editor_step(state, engine);
    CHECK(overflow_of("Tools").right == 0);
  }
}
