// The editor driven headlessly with synthetic mouse and keyboard input on a windowless
// ImGui context, against a fake engine that records every call.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <thread>

#include "fake_engine.h"
#include "test_support.h"
#include "ui/actions/editor_actions.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

namespace {

SpaceView six_point_space(const std::string& name = "grabs") {
  SpaceView v;
  v.name = name;
  v.frames = 20;
  v.labels = {"left", "right"};
  const double xy[6][2] = {{-1, -1}, {1, -1}, {0, 1}, {-0.5, 0}, {0.5, 0}, {0, -0.5}};
  for (int i = 0; i < 6; ++i) {
    v.points.push_back(
        {xy[i][0], xy[i][1], i < 3 ? PointKind::SourceClip : PointKind::DenseSample, i % 2});
    v.point_names.push_back(i < 3 ? "clip" + std::to_string(i) : "sample" + std::to_string(i));
  }
  QuantityColumn height;
  height.name = "wrist height", height.values = {1, 2, 3, 4, 5, 6};
  v.quantities.push_back(height);
  return v;
}

}  // namespace

TEST_CASE_FIXTURE(FakeEditor, "the plot canvas is laid out inside the window and fits the data") {
  editor_add_space(state, six_point_space(), true);
  const ScreenRect r = settle(state, engine);
  CHECK(r.width() > 300);
  CHECK(r.height() > 200);
  CHECK(r.x1 <= 1280);
  CHECK(r.y1 <= 720);
  for (const PlotPoint& p : active_space(state)->view.points)
    CHECK(r.contains(screen_of(state, {p.x, p.y})));
}

TEST_CASE_FIXTURE(FakeEditor,
                  "left-click at a plot position synthesises at those space coordinates") {
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  const Vec2d target{0.3, -0.2};
  const Vec2d screen = screen_of(state, target);
  // ImGui floors the mouse position to whole pixels: expect the coordinates of that pixel.
  const Vec2d pixel{std::floor(screen.x), std::floor(screen.y)};
  const Vec2d expected =
      screen_to_space(active_space(state)->plot.view, active_space(state)->plot.last_rect, pixel);
  const double px = 1 / active_space(state)->plot.view.pixels_per_unit;
  click(state, engine, screen, ImGuiMouseButton_Left);
  REQUIRE(fake.synth_calls.size() == 1);
  CHECK(fake.synth_calls[0].x == doctest::Approx(expected.x).epsilon(1e-9));
  CHECK(fake.synth_calls[0].y == doctest::Approx(expected.y).epsilon(1e-9));
  CHECK(std::abs(fake.synth_calls[0].x - target.x) <= px);
  CHECK(std::abs(fake.synth_calls[0].y - target.y) <= px);
  CHECK(fake.synth_calls[0].k == 4);
  CHECK(state.synth.active);
  CHECK(state.playback.playing);
  REQUIRE(!state.log.lines.empty());
  CHECK(state.log.lines.back() ==
        "synthesize x=" + log_number(expected.x) + " y=" + log_number(expected.y) + " k=4");
}

TEST_CASE_FIXTURE(FakeEditor, "the scene shows the synthesised pose and its trails") {
  state.options.preview_on_open = false;  // only the synthesis in the view
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  click(state, engine, screen_of(state, {0, 0}), ImGuiMouseButton_Left);
  const SceneRequest req = editor_step(state, engine);
  REQUIRE(req.view.skeletons.size() == 1);
  const render::SkeletonPose& pose = req.view.skeletons[0];
  CHECK(pose.label == "synthesised");
  CHECK(pose.color.r == render::kSynthesisedColor.r);
  CHECK_FALSE(pose.ghost);
  CHECK(pose.joint_positions.size() == 3);
  CHECK(pose.parents == std::vector<int>{-1, 0, 1});
  // Rest pose: Chest 20 cm above the Hips, the End Site 10 cm beyond RightHand along -X.
  CHECK((pose.joint_positions[1] - pose.joint_positions[0]).norm() == doctest::Approx(20));
  REQUIRE(pose.end_sites.size() == 3);
  CHECK((pose.end_sites[2] - pose.joint_positions[2]).norm() == doctest::Approx(10));
  REQUIRE(req.view.trails.size() == 2);  // root track and the right wrist
  CHECK(req.view.trails[0].points.size() == 20);
  CHECK(req.view.trails[0].points[19].z() == doctest::Approx(38));  // the root walks 2 cm a frame
  CHECK(req.view.trails[0].points[19].y() == 0);                    // on the ground
  CHECK(req.view.width_px > 100);
  CHECK(req.view.height_px > 100);
}

TEST_CASE_FIXTURE(FakeEditor,
                  "right-click on or near a sample previews it; far away does nothing") {
  state.options.preview_on_open = false;  // count only the user's previews
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  Vec2d s = screen_of(state, {0.5, 0});  // sample4
  click(state, engine, {s.x + 6, s.y - 3}, ImGuiMouseButton_Right);
  REQUIRE(fake.preview_calls.size() == 1);
  CHECK(fake.preview_calls[0] == 4);
  CHECK(state.preview.active);
  CHECK(state.preview.point == 4);
  CHECK(state.log.lines.back() == "preview sample=sample4");
  CHECK(fake.synth_calls.empty());
  // Hover names the sample.
  mouse_at(s.x, s.y);
  editor_step(state, engine);
  CHECK(active_space(state)->plot.hovered == 4);
  // 40 px from every point: no preview.
  Vec2d far = screen_of(state, {0, 0});
  const double ppu = active_space(state)->plot.view.pixels_per_unit;
  REQUIRE(0.5 * ppu > 40);
  click(state, engine, {far.x, far.y + 40}, ImGuiMouseButton_Right);
  CHECK(fake.preview_calls.size() == 1);
  const SceneRequest req = editor_step(state, engine);
  REQUIRE(req.view.skeletons.size() == 1);
  CHECK(req.view.skeletons[0].label == "preview");
  CHECK(req.view.skeletons[0].color.b == render::kPreviewColor.b);
}

TEST_CASE_FIXTURE(FakeEditor,
                  "opening a space shows its first source clip as a preview, without a log line") {
  SpaceView v = six_point_space();
  std::swap(v.points[0], v.points[4]);  // the first source clip is now point 1
  std::swap(v.point_names[0], v.point_names[4]);
  editor_add_space(state, std::move(v), true);
  const SceneRequest req = editor_step(state, engine);
  REQUIRE(fake.preview_calls.size() == 1);
  CHECK(fake.preview_calls[0] == 1);
  REQUIRE(req.view.skeletons.size() == 1);
  CHECK(req.view.skeletons[0].label == "preview");
  CHECK(state.log.lines.empty());
  // The user's first synthesis replaces the editor's own preview.
  click(state, engine, screen_of(state, {0.2, 0.2}), ImGuiMouseButton_Left);
  CHECK_FALSE(state.preview.active);
  CHECK(editor_step(state, engine).view.skeletons.size() == 1);
  // Clearing it does not bring it back.
  editor_clear_preview(state);
  editor_step(state, engine);
  CHECK(fake.preview_calls.size() == 1);
  // Two labels for three clips group them: colour by label. One label per clip: by quantity.
  CHECK(active_space(state)->plot.color_mode == ColorMode::Label);
  SpaceView own = six_point_space("own labels");
  own.labels = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i) own.points[i].label = i;
  editor_add_space(state, std::move(own), true);
  editor_step(state, engine);
  CHECK(active_space(state)->plot.color_mode == ColorMode::Quantity);
}

TEST_CASE_FIXTURE(FakeEditor,
                  "dragging with the left button synthesises once per frame and keeps the phase") {
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  const Vec2d start = screen_of(state, {-0.5, -0.5});
  mouse_at(start.x, start.y);
  editor_step(state, engine);
  mouse_button(ImGuiMouseButton_Left, true);
  editor_step(state, engine);
  REQUIRE(fake.synth_calls.size() == 1);
  double last_time = state.playback.time_s;
  for (int i = 1; i <= 12; ++i) {
    mouse_at(start.x + 5 * i, start.y - 3 * i);
    editor_step(state, engine);
    CHECK(fake.synth_calls.size() == static_cast<size_t>(1 + i));
    // Phase kept: time moved on by one frame, it did not restart.
    CHECK(state.playback.time_s > last_time);
    last_time = state.playback.time_s;
  }
  // A frame without movement does not synthesise again.
  editor_step(state, engine);
  CHECK(fake.synth_calls.size() == 13);
  // The last call is at the cursor's space coordinates.
  const LoadedSpace* sp = active_space(state);
  const Vec2d at = screen_to_space(sp->plot.view, sp->plot.last_rect,
                                   {std::floor(start.x + 60), std::floor(start.y - 36)});
  CHECK(fake.synth_calls.back().x == doctest::Approx(at.x).epsilon(1e-9));
  CHECK(fake.synth_calls.back().y == doctest::Approx(at.y).epsilon(1e-9));
  mouse_button(ImGuiMouseButton_Left, false);
  editor_step(state, engine);
  mouse_at(start.x + 100, start.y);
  editor_step(state, engine);
  CHECK(fake.synth_calls.size() == 13);  // released: moving no longer synthesises
  size_t synth_lines = 0;
  for (const std::string& l : state.log.lines) synth_lines += l.rfind("synthesize ", 0) == 0;
  CHECK(synth_lines == 13);
}

TEST_CASE_FIXTURE(
    FakeEditor, "zoom with the wheel and pan with the middle button keep the click mapping right") {
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  // Whole pixels, as ImGui floors the mouse; the space point exactly under that pixel.
  Vec2d p = screen_of(state, {0.25, 0.25});
  p = {std::floor(p.x), std::floor(p.y)};
  const Vec2d under =
      screen_to_space(active_space(state)->plot.view, active_space(state)->plot.last_rect, p);
  const double ppu0 = active_space(state)->plot.view.pixels_per_unit;
  // Zoom in twice at p: the point under the cursor stays put.
  mouse_at(p.x, p.y);
  editor_step(state, engine);
  mouse_wheel(2);
  editor_step(state, engine);
  CHECK(active_space(state)->plot.view.pixels_per_unit == doctest::Approx(ppu0 * 1.15 * 1.15));
  click(state, engine, p, ImGuiMouseButton_Left);
  REQUIRE(fake.synth_calls.size() == 1);
  CHECK(fake.synth_calls[0].x == doctest::Approx(under.x).epsilon(1e-9));
  CHECK(fake.synth_calls[0].y == doctest::Approx(under.y).epsilon(1e-9));
  // Elsewhere after the zoom: 50 px right of p is 50 / ppu units right of it.
  click(state, engine, {p.x + 50, p.y}, ImGuiMouseButton_Left);
  CHECK(fake.synth_calls.back().x ==
        doctest::Approx(under.x + 50 / (ppu0 * 1.15 * 1.15)).epsilon(1e-9));
  CHECK(fake.synth_calls.back().y == doctest::Approx(under.y).epsilon(1e-9));
  // Pan: middle-drag by (+40, -30) px moves the content with the mouse.
  const Vec2d q = p;
  mouse_at(q.x, q.y);
  editor_step(state, engine);
  mouse_button(ImGuiMouseButton_Middle, true);
  editor_step(state, engine);
  for (int i = 1; i <= 4; ++i) {
    mouse_at(q.x + 10 * i, q.y - 7.5 * i);
    editor_step(state, engine);
  }
  mouse_button(ImGuiMouseButton_Middle, false);
  editor_step(state, engine);
  const size_t before = fake.synth_calls.size();
  click(state, engine, {q.x + 40, q.y - 30}, ImGuiMouseButton_Left);
  REQUIRE(fake.synth_calls.size() == before + 1);
  CHECK(fake.synth_calls.back().x == doctest::Approx(under.x).epsilon(1e-9));
  CHECK(fake.synth_calls.back().y == doctest::Approx(under.y).epsilon(1e-9));
}

TEST_CASE_FIXTURE(
    FakeEditor,
    "keyboard: Space pauses, arrows nudge the point over the plot, F1 help, Ctrl+E exports") {
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  const Vec2d p = screen_of(state, {0, 0});
  click(state, engine, p, ImGuiMouseButton_Left);
  REQUIRE(state.playback.playing);
  editor_step(state, engine, {kKeySpace});
  CHECK_FALSE(state.playback.playing);
  const double ppu = active_space(state)->plot.view.pixels_per_unit;
  const Vec2d at = state.synth.at;
  const double phase = playback_phase(state.playback);
  editor_step(state, engine, {kKeyRight});  // mouse is over the plot: nudge by one pixel
  CHECK(state.synth.at.x == doctest::Approx(at.x + 1 / ppu));
  CHECK(state.synth.at.y == doctest::Approx(at.y));
  CHECK(playback_phase(state.playback) == doctest::Approx(phase));
  editor_step(state, engine, {kKeyUp});
  CHECK(state.synth.at.y == doctest::Approx(at.y + 1 / ppu));
  // Away from the plot (neither hovered nor focused: a click elsewhere takes the focus) the
  // arrows step frames.
  click(state, engine, {1000, 700}, ImGuiMouseButton_Left);
  const int frame = playback_frame(state.playback);
  editor_step(state, engine, {kKeyRight});
  CHECK(playback_frame(state.playback) == frame + 1);
  editor_step(state, engine, {state.keys.key_f1});
  CHECK(state.options.show_help);
  const SceneRequest f = editor_step(state, engine, {state.keys.key_f});
  CHECK(f.view.camera.frame_requested);
  editor_step(state, engine, {state.keys.key_e}, /*ctrl=*/true);
  REQUIRE(fake.written.size() == 1);
  // A relative name goes to the export folder (the current directory here), said in full.
  const std::string full = (std::filesystem::current_path() / "synth.bvh").string();
  CHECK(fake.written[0] == full);
  CHECK(state.log.lines.back() == "export path=" + full);
  CHECK(state.messages.status == "wrote " + full);
  const SceneRequest shot = editor_step(state, engine, {state.keys.key_f12});
  CHECK(shot.screenshot_path.find("manimo-") != std::string::npos);
  editor_report_screenshot(state, shot.screenshot_path, ok_status());
  CHECK(state.log.lines.back() == "screenshot path=" + shot.screenshot_path);
}

TEST_CASE_FIXTURE(FakeEditor, "errors show as messages and leave the state intact") {
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  click(state, engine, screen_of(state, {0, 0}), ImGuiMouseButton_Left);
  const Vec2d good = state.synth.at;
  fake.fail_synthesis = true;
  click(state, engine, screen_of(state, {0.5, 0.5}), ImGuiMouseButton_Left);
  CHECK(state.synth.active);
  CHECK(state.synth.at.x == good.x);
  REQUIRE(!state.messages.errors.empty());
  CHECK(state.messages.errors.back() == "synthesis failed: test");
  CHECK(state.log.lines.back() == "error message=synthesis failed: test");
  // A bad dropped file: a message, the loaded spaces untouched.
  editor_open_paths(state, engine, {"/tmp/not-a-space.txt", "/tmp/bad.bvh"});
  CHECK(state.spaces.size() == 1);
  CHECK(state.messages.errors.back() == "/tmp/bad.bvh:3: unknown keyword 'HIERARCH'");
  CHECK(state.messages.errors[state.messages.errors.size() - 2] ==
        "/tmp/not-a-space.txt: not a Manimo space file (bad magic)");
  CHECK(state.library.errors.size() == 1);
  bool logged_open = false;
  for (const std::string& l : state.log.lines) logged_open |= l == "open path=/tmp/bad.bvh";
  CHECK(logged_open);
  editor_step(state, engine);  // still draws
  // Export with nothing synthesised in a fresh state: a message, no write.
  EditorState empty;
  CHECK_FALSE(editor_export_current(empty, engine, "x.bvh"));
  CHECK(empty.messages.errors.back() ==
        "nothing to export: click in the plot to synthesise a motion first");
}

TEST_CASE("a build runs on a worker thread, the UI keeps drawing, Cancel stops it") {
  HeadlessImGui imgui;
  FakeEngine fake;
  Engine engine = fake.hooks();
  std::atomic<int> builds{0};
  EditorState state;
  test::Gate gate;  // after the state: opened before the state's jobs are joined
  engine.build_space = [&, opened = gate.opened](
                           const BuildRequest& req, const BuildProgressFn& progress,
                           const std::atomic<bool>& cancel) -> Result<SpaceView> {
    ++builds;
    // The slow build waits for the test's gate (opened after Cancel), so however loaded the
    // machine is it cannot finish first; samples == 7 is the fast path.
    if (req.params.samples != 7) {
      progress(0.5, "resampling");
      opened.wait();
    }
    if (cancel) return Error{"cancelled"};
    SpaceView v = six_point_space("built");
    v.residual_variance = {0.3, 0.02, 0.01, 0.005, 0.004};
    return v;
  };
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  for (const char* name : {"a", "b", "c"}) {
    LoadedClip c;
    c.name = name, c.file = std::string(name) + ".bvh", c.frames = 10, c.fps = 30, c.joints = 3;
    state.library.clips.push_back(c);
  }
  REQUIRE(editor_start_build(state, engine, editor_library_build_request(state)));
  // While it runs, frames go on and the plot still answers clicks (frame times while a
  // build runs: `manimo --bench-frames N --bench-build`).
  for (int i = 0; i < 5; ++i) editor_step(state, engine);
  CHECK(build_job_running(*state.build.job));
  click(state, engine, screen_of(state, {0, 0}), ImGuiMouseButton_Left);
  CHECK(fake.synth_calls.size() == 1);
  CHECK_FALSE(
      editor_start_build(state, engine, editor_library_build_request(state)));  // one at a time
  editor_cancel_build(state);
  gate.open();
  step_until_built(state, engine);
  CHECK_FALSE(state.build.job);
  // A cancel is not a failure: a status line and a `cancel` log line, no "build failed".
  REQUIRE(state.messages.errors.size() == 1);  // the refused second build only
  CHECK(state.messages.errors[0] == "a build is already running: wait for it or cancel it");
  CHECK(state.messages.status == "build of space cancelled");
  CHECK(state.log.lines.back() == "cancel name=space");
  CHECK(state.spaces.size() == 1);
  // A build that finishes adds the space, makes it active and logs it.
  state.build.params.samples = 7;  // the fake's fast path
  state.build.name = "built";
  REQUIRE(editor_start_build(state, engine, editor_library_build_request(state)));
  step_until_built(state, engine);
  REQUIRE(state.spaces.size() == 2);
  CHECK(state.active_space == 1);
  CHECK(state.spaces[1].view.name == "built");
  CHECK(state.build.last_residual_variance.size() == 5);
  CHECK(state.log.lines.back().rfind("build samples=3 seconds=", 0) == 0);
  CHECK(builds == 2);
  // Fewer than 3 clips: refused with a message.
  state.library.clips.resize(2);
  CHECK_FALSE(editor_start_build(state, engine, editor_library_build_request(state)));
  CHECK(state.messages.errors.back() == "a space needs at least 3 clips (2 selected)");
}

TEST_CASE("builds queued after a Cancel are still published, in queue order") {
  HeadlessImGui imgui;
  FakeEngine fake;
  Engine engine = fake.hooks();
  // "slow" builds wait for the gate (opened after Cancel); the others finish at once.
  EditorState state;
  test::Gate gate;  // after the state: opened before the state's jobs are joined
  engine.build_space = [opened = gate.opened](
                           const BuildRequest& req, const BuildProgressFn&,
                           const std::atomic<bool>& cancel) -> Result<SpaceView> {
    if (req.name.rfind("slow", 0) == 0) opened.wait();
    if (cancel) return Error{"cancelled"};
    return six_point_space(req.name);
  };
  auto request = [](const std::string& name) {
    BuildRequest r;
    r.name = name;
    r.files = {"a.bvh", "b.bvh", "c.bvh"};
    r.activate = false;
    return r;
  };
  for (int i = 0; i < 4; ++i) editor_queue_build(state, request("slow" + std::to_string(i)));
  editor_poll_build(state, engine);
  REQUIRE(state.build.background.size() == 2);  // the other two wait in the queue
  editor_cancel_build(state);
  CHECK(state.build.queue.empty());
  editor_queue_build(state, request("after1"));
  editor_queue_build(state, request("after2"));
  gate.open();
  for (int i = 0; i < 100 && editor_builds_pending(state); ++i) {
    editor_wait_for_running_jobs(state);
    editor_poll_build(state, engine);
  }
  CHECK_FALSE(editor_builds_pending(state));
  REQUIRE(state.spaces.size() == 2);
  CHECK(state.spaces[0].view.name == "after1");
  CHECK(state.spaces[1].view.name == "after2");
  // A cancel is not a failure: a `cancel` log line for each cancelled build, no error.
  CHECK(state.messages.errors.empty());
  std::vector<std::string> cancels;
  for (const std::string& l : state.log.lines)
    if (l.rfind("cancel ", 0) == 0) cancels.push_back(l);
  CHECK(cancels == std::vector<std::string>{"cancel name=slow0", "cancel name=slow1"});
}

TEST_CASE(
    "a worker's exceptions become the build's error, a throwing cache write keeps the space, a "
    "finished unpolled build is kept") {
  HeadlessImGui imgui;
  FakeEngine fake;
  Engine engine = fake.hooks();
  engine.build_space = [](const BuildRequest& req, const BuildProgressFn&,
                          const std::atomic<bool>&) -> Result<SpaceView> {
    if (req.name == "bad_alloc") throw std::bad_alloc();
    if (req.name == "int") throw 42;
    return six_point_space(req.name);
  };
  engine.save_space = [](const SpaceView&, const std::string&) -> Status {
    throw std::runtime_error("disk on fire");
  };
  EditorState state;
  auto wait_for_job = [&] {
    editor_wait_for_running_jobs(state);
    editor_poll_build(state, engine);
    REQUIRE_FALSE(state.build.job);
  };
  BuildRequest req;
  req.files = {"a.bvh", "b.bvh", "c.bvh"};
  req.name = "bad_alloc";
  REQUIRE(editor_start_build(state, engine, req));
  wait_for_job();
  CHECK(state.messages.errors.back() == "build failed: std::bad_alloc");
  req.name = "int";
  REQUIRE(editor_start_build(state, engine, req));
  wait_for_job();
  CHECK(state.messages.errors.back() == "build failed: unknown exception");
  req.name = "cached";
  req.cache_path = temp_dir("uifix_cache") + "/cached.space";
  REQUIRE(editor_start_build(state, engine, req));
  wait_for_job();
  // A cache write that throws costs only the cache: the built space is still published, with
  // no error of its own (and the earlier build failures are stale once a build works).
  CHECK(state.messages.errors.empty());
  REQUIRE(state.spaces.size() == 1);
  CHECK(state.spaces[0].view.name == "cached");
  // A build that finished but was never polled is published when the next one starts.
  req.cache_path.clear();
  req.name = "first";
  REQUIRE(editor_start_build(state, engine, req));
  job_wait<SpaceView>(*state.build.job);
  req.name = "second";
  REQUIRE(editor_start_build(state, engine, req));
  wait_for_job();
  REQUIRE(state.spaces.size() == 3);
  CHECK(state.spaces[1].view.name == "first");
  CHECK(state.spaces[2].view.name == "second");
}

TEST_CASE_FIXTURE(FakeEditor, "pins, pinned export and grid export go through the engine") {
  editor_add_space(state, six_point_space(), true);
  settle(state, engine);
  click(state, engine, screen_of(state, {0.1, 0.2}), ImGuiMouseButton_Left);
  editor_step(state, engine, {state.keys.key_p});
  click(state, engine, screen_of(state, {-0.3, 0.4}), ImGuiMouseButton_Left);
  editor_pin_current(state);
  LoadedSpace& sp = *active_space(state);
  REQUIRE(sp.pins.size() == 2);
  CHECK(sp.pins[0].name == "pin 1");
  CHECK(sp.pins[1].name == "pin 2");
  sp.pins[1].name = "reach/high";
  const std::string dir = temp_dir("ui_pins");
  const size_t calls = fake.synth_calls.size();
  CHECK(editor_export_pinned(state, engine, dir) == 2);
  CHECK(fake.synth_calls.size() == calls + 2);
  CHECK(fake.synth_calls[calls].x == doctest::Approx(sp.pins[0].at.x));
  CHECK(fake.written.back() == dir + "/reach_high.bvh");
  // Grid: 2 x 3 over the source clips' box [-1,1] x [-1,1].
  const std::vector<Vec2d> g = export_grid_points(sp.view, 2, 3);
  REQUIRE(g.size() == 6);
  CHECK(g[0].x == doctest::Approx(-1));
  CHECK(g[0].y == doctest::Approx(-1));
  CHECK(g[1].x == doctest::Approx(0));
  CHECK(g[5].x == doctest::Approx(1));
  CHECK(g[5].y == doctest::Approx(1));
  CHECK(editor_export_grid(state, engine, dir, 2, 3) == 6);
  CHECK(fake.written.back() == dir + "/grid_1_2.bvh");
  CHECK(state.log.lines.back() == "export path=" + dir + "/grid_1_2.bvh");
}

TEST_CASE_FIXTURE(FakeEditor, "switching spaces keeps each space's point and resynthesises it") {
  editor_add_space(state, six_point_space("grabs"), true);
  editor_add_space(state, six_point_space("walks"), false);
  CHECK(state.active_space == 0);
  settle(state, engine);
  click(state, engine, screen_of(state, {0.2, 0.1}), ImGuiMouseButton_Left);
  editor_set_active_space(state, engine, 1);
  CHECK_FALSE(state.synth.active);
  editor_set_active_space(state, engine, 0);
  CHECK(state.synth.active);
  CHECK(state.synth.at.x == doctest::Approx(fake.synth_calls[0].x));
}

TEST_CASE_FIXTURE(FakeEditor, "an editor frame with a 5000-point plot draws every point") {
  editor_add_space(state, make_benchmark_space(5000), true);
  state.spaces[0].view.frames = 90;
  settle(state, engine);
  click(state, engine, screen_of(state, {0.1, 0.1}), ImGuiMouseButton_Left);
  editor_preview_sample(state, engine, 7);
  const Vec2d inside = screen_of(state, {0, 0});
  mouse_at(inside.x, inside.y);  // hovering: the hit test runs every frame
  // The frame time of this scene is measured by `manimo --bench-frames` (docs/PERFORMANCE.md).
  size_t vertices = 0;
  for (int i = 0; i < 3; ++i) {
    editor_step(state, engine);
    vertices = static_cast<size_t>(ImGui::GetDrawData()->TotalVtxCount);
  }
  CHECK(vertices > 5000 * 4);  // every point is drawn
}

TEST_CASE_FIXTURE(FakeEditor,
                  "panels follow a window resize; the plot mapping stays right after it") {
  state.options.preview_on_open = false;
  editor_add_space(state, six_point_space(), true);
  const ScreenRect before = settle(state, engine);
  ImGui::GetIO().DisplaySize = ImVec2(1920, 1080);
  editor_step(state, engine);
  editor_step(state, engine);
  const ScreenRect after = active_space(state)->plot.last_rect;
  CHECK(after.width() > before.width() * 1.3);
  CHECK(after.height() > before.height() * 1.3);
  const Vec2d p = screen_of(state, {-0.25, 0.5});
  const Vec2d px{std::floor(p.x), std::floor(p.y)};
  const Vec2d expected = screen_to_space(active_space(state)->plot.view, after, px);
  click(state, engine, p, ImGuiMouseButton_Left);
  REQUIRE(fake.synth_calls.size() == 1);
  CHECK(fake.synth_calls[0].x == doctest::Approx(expected.x).epsilon(1e-9));
  CHECK(fake.synth_calls[0].y == doctest::Approx(expected.y).epsilon(1e-9));
}

TEST_CASE_FIXTURE(FakeEditor, "precise entry, clip exclusion for a rebuild, Ctrl+S and Ctrl+O") {
  state.options.preview_on_open = false;
  SpaceView v = six_point_space();
  for (int i = 0; i < 4; ++i) {
    ClipInfo c;
    c.name = "c" + std::to_string(i);
    c.file = "/d/c" + std::to_string(i) + ".bvh";
    v.clips.push_back(c);
  }
  editor_add_space(state, std::move(v), true);
  settle(state, engine);
  state.typed_x = "0.25";
  state.typed_y = "-0.75";
  REQUIRE(editor_synthesize_typed(state, engine));
  CHECK(fake.synth_calls.back().x == 0.25);
  CHECK(fake.synth_calls.back().y == -0.75);
  state.typed_y = "abc";
  CHECK_FALSE(editor_synthesize_typed(state, engine));
  CHECK(state.messages.errors.back() == "coordinates: type two numbers, e.g. x 0.25 and y -1.5");
  CHECK(state.synth.at.y == -0.75);  // unchanged
  active_space(state)->view.clips[2].included = false;
  const BuildRequest r = editor_rebuild_request(state);
  CHECK(r.files == std::vector<std::string>{"/d/c0.bvh", "/d/c1.bvh", "/d/c3.bvh"});
  CHECK(r.name == "grabs");
  state.exporting.space_path = "/tmp/g.space";
  editor_step(state, engine, {state.keys.key_s}, /*ctrl=*/true);
  CHECK(fake.written.back() == "/tmp/g.space");
  CHECK(active_space(state)->view.file == "/tmp/g.space");
  CHECK(state.settings.recent.front() == "/tmp/g.space");
  editor_step(state, engine, {state.keys.key_o}, /*ctrl=*/true);
  for (int i = 0; i < 3; ++i) editor_step(state, engine);  // tab, focus request, activation
  CHECK(ImGui::GetIO().WantTextInput);                     // the path field has the keyboard
  editor_step(state, engine, {kKeySpace});
  CHECK(state.playback.playing);  // typing a space in the field does not pause playback
}
