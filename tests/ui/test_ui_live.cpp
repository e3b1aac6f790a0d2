// Live re-embedding in the editor (ui/actions/live_actions.cpp and the build panel's
// sliders), headless: dragging a slider re-embeds on the worker while the shown space stays,
// changes made meanwhile coalesce into one, the plot ends at the last value, a failure is one
// line and keeps the space, Revert brings the built space back. Then the core engine's hook
// on a real built space.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "core/space/live_reembed.h"
#include "core/space/space_builder.h"
#include "fake_engine.h"
#include "read_clips.h"
#include "ui/engine/engine_core.h"
#include "ui/panels/panels.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

namespace {

// 4 clips and 6 dense samples of a one-pass build at N = 10.
SpaceView small_built_space() {
  SpaceView v;
  v.name = "walks";
  v.frames = 20;
  v.dims = 2;
  for (int i = 0; i < 10; ++i) {
    const double x = 0.1 * i, y = (i % 3) * 0.2;
    v.points.push_back({x, y, i < 4 ? PointKind::SourceClip : PointKind::DenseSample, -1});
    v.point_names.push_back(i < 4 ? "clip" + std::to_string(i) : "sample " + std::to_string(i));
    v.coords.push_back(x), v.coords.push_back(y);
  }
  v.params.samples = 10;
  v.params.neighbors = 0;
  v.engine_data = std::make_shared<int>(0);
  return v;
}

// A live_reembed hook that records its calls, waits at a gate, and puts every point k / 100
// right of its built place (so the shown plot tells which k made it); k 1 or 2 fails as a
// disconnected graph does.
struct LiveFake {
  std::mutex mutex;
  std::vector<SpaceParameters> calls;
  std::shared_future<void> gate;
  std::atomic<bool> saw_cancel{false};

  void install(Engine& e) {
    e.live_reembed = [this](const SpaceView& view, const SpaceParameters& p,
                            const std::atomic<bool>& cancel) -> Result<SpaceView> {
      {
        std::lock_guard<std::mutex> lock(mutex);
        calls.push_back(p);
      }
      if (gate.valid()) gate.wait();
      if (cancel) {
        saw_cancel = true;
        return Error{kCancelledError};
      }
      if (p.neighbors == 1 || p.neighbors == 2)
        return Error{"clips: ISOMAP: the " + std::to_string(p.neighbors) +
                     "-nearest-neighbour graph has 2 connected components; use a larger k"};
      SpaceView out = view;
      out.params = p;
      for (size_t i = 0; i < out.points.size(); ++i)  // from the built places, as the core does
        out.points[i].x = out.coords[2 * i] = 0.1 * static_cast<double>(i) + p.neighbors / 100.0;
      out.engine_data = std::make_shared<int>(p.neighbors);  // a new space each time
      return out;
    };
  }
  size_t call_count() {
    std::lock_guard<std::mutex> lock(mutex);
    return calls.size();
  }
};

// One frame of the build panel alone, after the editor's poll (as editor_frame does).
void panel_frame(EditorState& state, const Engine& engine) {
  editor_poll_live(state, engine);
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(500, 700));
  ImGui::Begin("panel");
  build_panel(state, engine);
  ImGui::End();
  ImGui::Render();
}

// Frames until no live job runs or waits (each frame shows what finished and starts the next).
void settle_live(EditorState& state, const Engine& engine) {
  for (int i = 0; i < 200 && editor_live_busy(state); ++i) {
    editor_wait_for_running_jobs(state);
    panel_frame(state, engine);
  }
  REQUIRE_FALSE(editor_live_busy(state));
}

double first_x(const EditorState& state) { return active_space(state)->view.points[0].x; }

}  // namespace

TEST_CASE_FIXTURE(FakeEditor, "dragging the k slider re-embeds on the worker; the plot follows") {
  LiveFake live;
  Gate gate;
  live.gate = gate.opened;
  live.install(engine);
  editor_add_space(state, small_built_space(), true);
  PinnedPoint pin;
  pin.name = "pin 1", pin.at = {0.3, 0.2};
  active_space(state)->pins.push_back(pin);
  active_space(state)->pins_key.path = "/tmp/walks.space";
  const void* built = active_space(state)->view.engine_data.get();
  mouse_at(-1, -1);
  panel_frame(state, engine);
  panel_frame(state, engine);
  const ScreenRect k = state.live.slider_rects[0];
  REQUIRE(k.width() > 50);
  auto at = [&](double f) { mouse_at(k.x0 + f * k.width(), (k.y0 + k.y1) / 2); };

  // Press on the slider, drag right over three frames, release.
  at(0.5);
  panel_frame(state, engine);
  mouse_button(0, true);
  panel_frame(state, engine);
  REQUIRE(state.live.job != nullptr);  // the first value went to the worker at once
  const int first_k = state.live.job_params.neighbors;
  CHECK(first_k >= 13);
  CHECK(first_k <= 17);
  at(0.7);
  panel_frame(state, engine);
  at(0.95);
  panel_frame(state, engine);
  mouse_button(0, false);
  panel_frame(state, engine);
  const int last_k = state.live.params.neighbors;
  CHECK(last_k >= 28);
  // While the worker waits, the built space stays shown and the newest value waits alone.
  CHECK(active_space(state)->view.engine_data.get() == built);
  CHECK(first_x(state) == 0.0);
  CHECK(state.live.has_pending);
  CHECK(state.live.pending.neighbors == last_k);
  // The worker reaches the gate in its own time (up to 10 s on a loaded machine).
  for (int i = 0; i < 1000 && live.call_count() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK(live.call_count() == 1);

  gate.open();
  settle_live(state, engine);
  // The first result was shown, then the last value's: the one in between never ran.
  CHECK(live.call_count() == 2);
  CHECK(state.live.updates == 2);
  CHECK(active_space(state)->view.params.neighbors == last_k);
  CHECK(first_x(state) == doctest::Approx(last_k / 100.0));
  CHECK(state.log.lines.back().find("reembed neighbors=" + std::to_string(last_k)) == 0);
  // The pins stay (in memory: not under the built file's key); the space is unsaved.
  LoadedSpace& shown = *active_space(state);
  REQUIRE(shown.pins.size() == 1);
  CHECK(shown.pins[0].at.x == 0.3);
  CHECK(shown.pins_key.path.empty());
  CHECK(shown.view.file.empty());
  REQUIRE(shown.live_original != nullptr);

  // Revert: the built space and its pins' key come back; the sliders follow it.
  editor_live_revert(state, engine);
  CHECK(active_space(state)->view.engine_data.get() == built);
  CHECK(active_space(state)->pins_key.path == "/tmp/walks.space");
  CHECK(active_space(state)->live_original == nullptr);
  CHECK(state.live.params.neighbors == 0);
}

TEST_CASE_FIXTURE(FakeEditor, "k too small: one error line, the shown space stays") {
  LiveFake live;
  live.install(engine);
  editor_add_space(state, small_built_space(), true);
  panel_frame(state, engine);
  const void* built = active_space(state)->view.engine_data.get();
  SpaceParameters p = state.live.params;
  for (int k : {2, 1}) {
    p.neighbors = k;
    REQUIRE(editor_live_change(state, engine, p));
    settle_live(state, engine);
    CHECK(active_space(state)->view.engine_data.get() == built);
  }
  int live_errors = 0;
  for (const std::string& e : state.messages.errors)
    live_errors += e.rfind("live re-embedding: ", 0) == 0;
  CHECK(live_errors == 1);  // the newest replaces the older
  CHECK(state.live.error ==
        "clips: ISOMAP: the 1-nearest-neighbour graph has 2 connected components; use a larger k");
  // A good k shows its space and clears the error.
  p.neighbors = 6;
  editor_live_change(state, engine, p);
  settle_live(state, engine);
  CHECK(active_space(state)->view.params.neighbors == 6);
  CHECK(state.live.error.empty());
  CHECK(state.messages.errors.empty());
}

TEST_CASE_FIXTURE(FakeEditor, "a change after a long-running job cancels it; the newest is shown") {
  LiveFake live;
  Gate gate;
  live.gate = gate.opened;
  live.install(engine);
  editor_add_space(state, small_built_space(), true);
  panel_frame(state, engine);
  SpaceParameters p = state.live.params;
  p.neighbors = 5;
  editor_live_change(state, engine, p);
  std::this_thread::sleep_for(std::chrono::duration<double>(kLiveStaleAfterS + 0.05));
  p.neighbors = 9;
  editor_live_change(state, engine, p);
  CHECK(state.live.job->cancel);
  gate.open();
  settle_live(state, engine);
  CHECK(live.saw_cancel);
  CHECK(state.live.updates == 1);
  CHECK(active_space(state)->view.params.neighbors == 9);
  CHECK(state.messages.errors.empty());  // a cancel is not a failure
}

TEST_CASE_FIXTURE(FakeEditor,
                  "the sliders follow the active space, and a switch drops the result") {
  LiveFake live;
  Gate gate;
  live.gate = gate.opened;
  live.install(engine);
  SpaceView a = small_built_space();
  SpaceView b = small_built_space();
  b.name = "grabs";
  b.params.samples = 8;
  b.params.lambda = 1.5;
  editor_add_space(state, a, true);
  editor_add_space(state, b, false);
  panel_frame(state, engine);
  CHECK(state.live.params.samples == 10);
  SpaceParameters p = state.live.params;
  p.neighbors = 7;
  editor_live_change(state, engine, p);
  editor_set_active_space(state, engine, 1);
  panel_frame(state, engine);
  CHECK(state.live.params.samples == 8);
  CHECK(state.live.params.lambda == 1.5);
  gate.open();
  settle_live(state, engine);
  CHECK(state.live.updates == 0);  // made for "walks", which is not shown any more
  CHECK(state.spaces[0].view.params.neighbors == 0);
}

TEST_CASE("the core engine re-embeds a built space live, preparing it once") {
  HeadlessImGui imgui;
  const Engine engine = make_core_engine();
  SpaceParameters params;
  params.samples = 200;
  params.time_limit_s = 60;
  auto built = build_space(read_demo_clips("walk"), params);
  REQUIRE_MESSAGE(built.ok(), built.error());
  EditorState state;
  state.options.preview_on_open = false;
  editor_add_space(
      state, make_space_view(std::make_shared<const Space>(std::move(*built)), "walks"), true);
  panel_frame(state, engine);
  SpaceParameters p = state.live.params;
  p.neighbors = 8;
  REQUIRE(editor_live_change(state, engine, p));
  settle_live(state, engine);
  REQUIRE_MESSAGE(state.live.error.empty(), state.live.error);
  const auto* shown = static_cast<const Space*>(active_space(state)->view.engine_data.get());
  CHECK(shown->neighbors_used == 8);
  REQUIRE(active_space(state)->view.live != nullptr);
  const void* prepared = active_space(state)->view.live->prepared.get();
  CHECK(prepared != nullptr);
  p.samples = 120;
  editor_live_change(state, engine, p);
  settle_live(state, engine);
  shown = static_cast<const Space*>(active_space(state)->view.engine_data.get());
  CHECK(shown->embedded_count() == 120);
  CHECK(active_space(state)->view.live->prepared.get() == prepared);  // reused, not redone
  // k = 2 disconnects the clips' graph: the error line, and the 120-sample space stays.
  p.neighbors = 2;
  editor_live_change(state, engine, p);
  settle_live(state, engine);
  CHECK(state.live.error.find("connected components; use a larger k") != std::string::npos);
  CHECK(static_cast<const Space*>(active_space(state)->view.engine_data.get()) == shown);
}

TEST_CASE_FIXTURE(FakeEditor, "showing the sliders prepares the space once, on a worker") {
  std::atomic<int> prepared{0};
  engine.live_prepare = [&](const SpaceView& view, const std::atomic<bool>&) -> Status {
    CHECK(view.live != nullptr);
    ++prepared;
    return ok_status();
  };
  LiveFake live;
  live.install(engine);
  SpaceView b = small_built_space();
  b.name = "grabs";
  editor_add_space(state, small_built_space(), true);
  editor_add_space(state, b, false);
  for (int i = 0; i < 3; ++i) {
    panel_frame(state, engine);
    editor_wait_for_running_jobs(state);
  }
  CHECK(prepared == 1);
  editor_set_active_space(state, engine, 1);
  for (int i = 0; i < 3; ++i) {
    panel_frame(state, engine);
    editor_wait_for_running_jobs(state);
  }
  CHECK(prepared == 2);
  CHECK(live.call_count() == 0);  // preparing is not re-embedding: the spaces are as built
  CHECK(state.live.updates == 0);
}

TEST_CASE_FIXTURE(FakeEditor,
                  "Revert while a job runs does not wait for it, and drops its result") {
  LiveFake live;
  Gate gate;
  live.install(engine);
  editor_add_space(state, small_built_space(), true);
  panel_frame(state, engine);
  const void* built = active_space(state)->view.engine_data.get();
  SpaceParameters p = state.live.params;
  p.neighbors = 5;
  editor_live_change(state, engine, p);
  settle_live(state, engine);
  REQUIRE(active_space(state)->live_original != nullptr);
  live.gate = gate.opened;  // no worker runs now: the next one waits at the gate
  p.neighbors = 7;
  editor_live_change(state, engine, p);
  CHECK(editor_live_revert(state, engine));  // returns at once, the worker still waits
  CHECK(active_space(state)->view.engine_data.get() == built);
  gate.open();
  settle_live(state, engine);
  CHECK(active_space(state)->view.engine_data.get() == built);  // the late result is dropped
  CHECK(active_space(state)->live_original == nullptr);
  CHECK(state.live.updates == 1);
}

TEST_CASE_FIXTURE(FakeEditor,
                  "Rebuild at these values asks a full build with the sliders' values") {
  LiveFake live;
  live.install(engine);
  BuildRequest asked;
  engine.build_space = [&](const BuildRequest& r, const BuildProgressFn&,
                           const std::atomic<bool>&) -> Result<SpaceView> {
    asked = r;
    SpaceView v = small_built_space();
    v.params = r.params;
    return v;
  };
  SpaceView v = small_built_space();
  for (int i = 0; i < 4; ++i) {
    ClipInfo c;
    c.name = "clip" + std::to_string(i), c.file = "/clips/clip" + std::to_string(i) + ".bvh";
    v.clips.push_back(c);
  }
  editor_add_space(state, v, true);
  panel_frame(state, engine);
  SpaceParameters p = state.live.params;
  p.neighbors = 9, p.samples = 8, p.lambda = 1.5;
  editor_live_change(state, engine, p);
  settle_live(state, engine);
  REQUIRE(editor_live_rebuild(state, engine));
  step_until_built(state, engine);
  CHECK(asked.files.size() == 4);
  CHECK(asked.params.neighbors == 9);
  CHECK(asked.params.samples == 8);
  CHECK(asked.params.lambda == 1.5);
  CHECK(active_space(state)->view.params.neighbors == 9);
  CHECK(active_space(state)->live_original == nullptr);  // the rebuilt space is the built one
}
