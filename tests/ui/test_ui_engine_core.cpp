// The editor on the real engine: the demo library opens as three spaces (grabs first),
// synthesis and preview go through core, and save/open round-trips the space file.
#include <doctest/doctest.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "core/base/atomic_file.h"
#include "core/motion/kinematics.h"
#include "core/space/space_file.h"
#include "test_support.h"
#include "ui/actions/demo_library.h"
#include "ui/actions/editor_actions.h"
#include "ui/actions/space_cache.h"
#include "ui/engine/engine_core.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;

namespace {
const std::string kDemo = std::string(MANIMO_SOURCE_DIR) + "/assets/demo";

double max_joint_difference(const Motion& a, const Motion& b) {
  double worst = 0;
  for (int f = 0; f < a.frame_count; ++f) {
    const WorldPose pa = forward_kinematics(a, f), pb = forward_kinematics(b, f);
    for (size_t j = 0; j < pa.positions.size(); ++j)
      worst = std::max(worst, (pa.positions[j] - pb.positions[j]).norm());
  }
  return worst;
}
}  // namespace

TEST_CASE("the demo library lists three groups, grabs first") {
  Result<std::vector<BuildRequest>> r = demo_build_requests(kDemo);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error()));
  REQUIRE(r->size() == 3);
  CHECK((*r)[0].name == "grabs");
  CHECK((*r)[0].files.size() == 9);
  CHECK((*r)[0].params.cycle == CycleMode::None);
  CHECK((*r)[1].name == "walks");
  CHECK((*r)[1].params.cycle == CycleMode::Auto);
  for (const BuildRequest& b : *r)
    for (const std::string& f : b.files) CHECK(std::filesystem::exists(f));
  Result<std::vector<BuildRequest>> missing = demo_build_requests("/nonexistent");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().find("/nonexistent/library.json") != std::string::npos);
}

namespace {
struct DemoOpen {
  double first_s = -1, all_s = 0, worst_frame_ms = 0;
  double cpu_s = 0;  // this process's CPU time (all threads): robust to other load on the machine
};

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
// Opens the demo and runs editor frames until every space is there.
DemoOpen open_demo(EditorState& state, const Engine& engine, bool as_dropped_path,
                   const std::string& demo = kDemo) {
  DemoOpen t;
  const double cpu0 = process_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  if (as_dropped_path)
    editor_open_paths(state, engine, {demo});  // what `manimo` with no paths does
  else
    editor_open_demo(state, engine, demo);
  // Each frame first waits for the running jobs (no polling), then publishes what finished.
  for (int i = 0; i < 6000 && (editor_builds_pending(state) || state.spaces.empty()); ++i) {
    editor_wait_for_running_jobs(state);
    const auto f0 = std::chrono::steady_clock::now();
    test::editor_step(state, engine);
    t.worst_frame_ms = std::max(
        t.worst_frame_ms,
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
    if (t.first_s < 0 && !state.spaces.empty())
      t.first_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (t.first_s < 0 && !state.spaces.empty())
    t.first_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.all_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu_s = process_cpu_s() - cpu0;
  return t;
}

// A copy of the demo library without its prebuilt spaces, in a directory of its own.
std::string demo_copy_without_spaces(const std::string& tag) {
  const std::string dir = test::temp_dir(tag);
  std::filesystem::copy(
      kDemo, dir,
      std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove_all(dir + "/spaces");
  return dir;
}

int lines_starting(const EditorState& state, const std::string& prefix) {
  int n = 0;
  for (const std::string& l : state.log.lines) n += l.rfind(prefix, 0) == 0;
  return n;
}
}  // namespace

TEST_CASE("the demo opens its prebuilt spaces with no build; a damaged one is built instead") {
  test::HeadlessImGui imgui;
  Engine engine = make_core_engine();
  const std::string cache = test::temp_dir("ui_demo_prebuilt_cache");
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  EditorState state;
  const DemoOpen t = open_demo(state, engine, true);
  MESSAGE("demo start from the shipped spaces: first space after "
          << t.first_s << " s, all three after " << t.all_s << " s (CPU " << t.cpu_s << " s)");
  for (const std::string& e : state.messages.errors) MESSAGE("error: " << e);
  REQUIRE(state.spaces.size() == 3);
  CHECK(lines_starting(state, "open path=" + kDemo + "/spaces/") == 3);
  CHECK(lines_starting(state, "build ") == 0);  // nothing built
  REQUIRE(lines_starting(state, "ready spaces=3 seconds=") == 1);
  CHECK(state.log.lines.back().rfind("ready spaces=3 seconds=", 0) == 0);
  MESSAGE(state.log.lines.back());
  CHECK(state.spaces[0].view.name == "grabs");
  CHECK(state.spaces[1].view.name == "walks");
  CHECK(state.spaces[2].view.name == "step-overs");
  CHECK(state.active_space == 0);
  // The shipped spaces name their clips relative to the library; the editor's view points at
  // this clone's files (the per-clip panel and rebuilds read them).
  for (const LoadedSpace& s : state.spaces)
    for (const ClipInfo& c : s.view.clips) {
      CHECK(c.file.rfind(kDemo + "/", 0) == 0);
      CHECK(std::filesystem::exists(c.file));
    }
  CHECK(editor_rebuild_request(state).files.size() == 9);
  // Saving a shipped space (Ctrl+S) writes those resolved files, not the library-relative
  // names: the saved file's clips are found wherever it is opened from.
  const std::string saved = test::temp_dir("ui_demo_save") + "/grabs.space";
  REQUIRE(editor_save_space(state, engine, saved));
  Result<Space> reread = load_space(saved);
  REQUIRE_MESSAGE(reread.ok(), reread.error());
  REQUIRE(reread->clips.size() == 9);
  for (const SpaceClip& c : reread->clips) {
    CHECK(c.file.rfind(kDemo + "/grab/", 0) == 0);
    CHECK(std::filesystem::exists(c.file));
  }

  // A damaged shipped grab space (its key still matching): built instead, no crash; the
  // other two still open from their files.
  const std::string copy = test::temp_dir("ui_demo_damaged");
  std::filesystem::copy(
      kDemo, copy,
      std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  Result<std::string> bytes = read_file(copy + "/spaces/grab.space");
  REQUIRE(bytes.ok());
  std::string damaged = *bytes;
  damaged[damaged.size() / 2] ^= 0x5a;
  REQUIRE(write_file_atomically(copy + "/spaces/grab.space", damaged).ok());
  EditorState d;
  open_demo(d, engine, true, copy);
  for (const std::string& l : d.log.lines) MESSAGE(l);
  REQUIRE(d.spaces.size() == 3);
  CHECK(d.spaces[0].view.name == "grabs");
  CHECK(d.active_space == 0);
  CHECK(lines_starting(d, "build samples=") == 1);
  CHECK(lines_starting(d, "open path=" + copy + "/spaces/") == 2);
  CHECK(lines_starting(d, "ready spaces=3 ") == 1);
  // The rebuilt grab space went to the user cache; a truncated shipped file now opens that.
  REQUIRE(write_file_atomically(copy + "/spaces/grab.space", damaged.substr(0, 100)).ok());
  EditorState e;
  open_demo(e, engine, true, copy);
  REQUIRE(e.spaces.size() == 3);
  CHECK(lines_starting(e, "build ") == 0);
  CHECK(lines_starting(e, "open path=" + cache + "/manimo/demo-grabs-") == 1);
  // An edited clip changes the key: that group is built, not opened from a stale file.
  Result<std::string> clip = read_file(copy + "/walk/walk_normal_1.bvh");
  REQUIRE(clip.ok());
  REQUIRE(write_file_atomically(copy + "/walk/walk_normal_1.bvh", *clip + "\n").ok());
  EditorState f;
  open_demo(f, engine, true, copy);
  REQUIRE(f.spaces.size() == 3);
  CHECK(lines_starting(f, "build samples=") == 1);
  CHECK(lines_starting(f, "open path=" + copy + "/spaces/walk.space") == 0);
  unsetenv("XDG_CACHE_HOME");
  std::filesystem::remove_all(copy);
}

TEST_CASE("the editor builds the demo library as three spaces, then opens them from the cache") {
  test::HeadlessImGui imgui;
  Engine engine = make_core_engine();
  const std::string cache = test::temp_dir("ui_demo_cache");
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  const std::string demo = demo_copy_without_spaces("ui_demo_nospaces");
  EditorState cold;
  const DemoOpen c = open_demo(cold, engine, false, demo);
  MESSAGE("demo cold start (building): first space after "
          << c.first_s << " s, all three after " << c.all_s << " s (CPU " << c.cpu_s
          << " s); slowest UI frame meanwhile " << c.worst_frame_ms << " ms");
  for (const std::string& l : cold.log.lines) MESSAGE(l);
  for (const std::string& e : cold.messages.errors) MESSAGE("error: " << e);
  REQUIRE(cold.spaces.size() == 3);
  CHECK(cold.active_space == 0);  // grabs shown first; later builds do not steal focus
  int build_lines = 0;
  for (const std::string& l : cold.log.lines) build_lines += l.rfind("build samples=", 0) == 0;
  CHECK(build_lines == 3);

  EditorState state;
  const DemoOpen w = open_demo(state, engine, true, demo);
  MESSAGE("demo warm start (cache): first space after "
          << w.first_s << " s, all three after " << w.all_s << " s (CPU " << w.cpu_s << " s)");
  int open_lines = 0;
  for (const std::string& l : state.log.lines) open_lines += l.rfind("open path=" + cache, 0) == 0;
  CHECK(open_lines == 3);
  for (const std::string& l : state.log.lines) CHECK(l.rfind("build ", 0) != 0);  // nothing rebuilt
  unsetenv("XDG_CACHE_HOME");
  REQUIRE(state.spaces.size() == 3);
  CHECK(state.spaces[0].view.name == "grabs");
  CHECK(state.spaces[1].view.name == "walks");
  CHECK(state.active_space == 0);
  const SpaceView& grabs = state.spaces[0].view;
  CHECK(grabs.points.size() > 9);
  CHECK(grabs.clips.size() == 9);
  CHECK(grabs.point_names[0].rfind("grab_", 0) == 0);
  CHECK(grabs.quantities.size() >= 1);
  // The colour list: the physical quantities (core/control/quantities.h), a column each.
  CHECK(grabs.quantities[0].name == "wrist_peak.x");
  CHECK(grabs.quantities[4].name == "wrist_end.y");
  CHECK(grabs.quantities[0].values.size() == grabs.points.size());
  CHECK(state.spaces[0].view.points.size() == cold.spaces[0].view.points.size());

  // Clicking exactly on a source clip reproduces it (synthesis through core).
  const Space& space = *static_cast<const Space*>(grabs.engine_data.get());
  REQUIRE(editor_synthesize_at(state, engine, {grabs.points[4].x, grabs.points[4].y}, false));
  CHECK(max_joint_difference(state.synth.output.motion, space.samples[4]) < 1e-6);
  CHECK(state.synth.output.neighbors[0] == 4);
  // Preview a dense sample.
  REQUIRE(editor_preview_sample(state, engine, static_cast<int>(grabs.points.size()) - 1));
  CHECK(state.preview.motion.frame_count == space.frames);
  // The right wrist end heights span the grab grid's low..high targets.
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 9; ++i)
    lo = std::min(lo, grabs.quantities[4].values[i]),
    hi = std::max(hi, grabs.quantities[4].values[i]);
  MESSAGE("grab clips' right wrist end height: " << lo << " .. " << hi << " cm");
  CHECK(hi - lo > 20);

  // The per-clip panel's preprocessing: walks get one cut cycle each, warped to L frames.
  editor_set_active_space(state, engine, 1);
  REQUIRE(editor_inspect_preprocessing(state, engine));
  REQUIRE(state.preprocessing.job);
  job_wait(*state.preprocessing.job);
  test::editor_step(state, engine);
  CHECK_FALSE(state.preprocessing.job);
  const SpaceView& walks = state.spaces[1].view;
  REQUIRE(walks.clips.size() == 12);
  int references = 0;
  for (const ClipInfo& c : walks.clips) {
    CHECK(c.period_s > 0.4);
    CHECK(c.source_frames == engine.inspect_clip(c.file)->frames);
    CHECK(c.cycle_end - c.cycle_begin >= 50);
    REQUIRE(c.warp.size() == static_cast<size_t>(walks.frames));
    CHECK(std::is_sorted(c.warp.begin(), c.warp.end()));
    CHECK(c.warp.front() >= c.cycle_begin);
    CHECK(c.warp.back() <= c.cycle_end);
    references += c.reference;
  }
  CHECK(references == 1);
  MESSAGE("walk_normal_1: cycle " << walks.clips[0].cycle_begin << ".." << walks.clips[0].cycle_end
                                  << ", period " << walks.clips[0].period_s
                                  << " s, L = " << walks.frames);
  editor_set_active_space(state, engine, 0);

  // Export and save/open through the hooks; files are complete.
  const std::string dir = test::temp_dir("ui_core");
  REQUIRE(editor_export_current(state, engine, dir + "/synth.bvh"));
  Result<LoadedClip> back = engine.inspect_clip(dir + "/synth.bvh");
  REQUIRE(back.ok());
  CHECK(back->frames == space.frames);
  REQUIRE(editor_save_space(state, engine, dir + "/grabs.space"));
  REQUIRE(editor_open_space(state, engine, dir + "/grabs.space"));
  CHECK(state.spaces.size() == 4);
  CHECK(state.spaces[3].view.points.size() == grabs.points.size());
  // A corrupt space file: a message, nothing else changes.
  REQUIRE(write_file_atomically(dir + "/bad.space", "MANIMO-SPACE garbage").ok());
  CHECK_FALSE(editor_open_space(state, engine, dir + "/bad.space"));
  CHECK(state.spaces.size() == 4);
  MESSAGE("corrupt space file message: " << state.messages.errors.back());
}

TEST_CASE("real data through the editor: the shared Bandai walks build into a labelled space") {
  MANIMO_REQUIRE_BANDAI(dir);
  test::HeadlessImGui imgui;
  Engine engine = make_core_engine();
  EditorState state;
  for (const std::string& f : test::bandai_files("walk")) editor_add_clips(state, engine, f);
  REQUIRE(state.library.clips.size() == 35);
  CHECK(state.library.errors.empty());
  state.build.params.samples = 300;
  state.build.params.time_limit_s = 5;
  state.build.name = "bandai walks";
  REQUIRE(editor_start_build(state, engine, editor_library_build_request(state)));
  test::step_until_built(state, engine);
  for (const std::string& e : state.messages.errors) MESSAGE("error: " << e);
  REQUIRE(state.spaces.size() == 1);
  const SpaceView& v = state.spaces[0].view;
  MESSAGE(state.log.lines.back() << "; labels: " << v.labels.size()
                                 << "; points: " << v.points.size());
  CHECK(v.clips.size() == 35);
  CHECK(v.labels.size() >= 3);  // walking styles from the file names
  CHECK(v.residual_variance.size() == 5);
  // A click in the middle of the plot synthesises a 22-joint motion through core.
  const ScreenRect r = state.spaces[0].plot.last_rect;
  test::mouse_at(0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1));
  test::editor_step(state, engine);
  test::mouse_button(ImGuiMouseButton_Left, true);
  test::editor_step(state, engine);
  test::mouse_button(ImGuiMouseButton_Left, false);
  test::editor_step(state, engine);
  REQUIRE(state.synth.active);
  CHECK(state.synth.output.motion.joint_count() == 22);
  CHECK(state.log.lines.back().rfind("synthesize x=", 0) == 0);
}

TEST_CASE("a space built in the editor is kept in the cache, listed in Recent, and pruned") {
  test::HeadlessImGui imgui;
  Engine engine = make_core_engine();
  EditorState state;
  const std::string kept = test::temp_dir("ui_built_spaces") + "/built";
  state.built_spaces_dir = kept;
  // Twelve older builds already there: after this one, only the newest ten stay.
  std::filesystem::create_directories(kept);
  const auto old_time = std::filesystem::file_time_type::clock::now() - std::chrono::hours(24);
  for (int i = 0; i < 12; ++i) {
    const std::string f = kept + "/old-" + std::to_string(i) + ".space";
    REQUIRE(write_file_atomically(f, "x").ok());
    std::filesystem::last_write_time(f, old_time + std::chrono::minutes(i));
  }
  for (const char* g : {"high_center", "middle_center", "low_center", "middle_left"})
    editor_add_clips(state, engine, kDemo + "/grab/grab_" + g + ".bvh");
  state.build.params.samples = 40;
  state.build.params.cycle = CycleMode::None;
  state.build.name = "my grabs";
  REQUIRE(editor_start_build(state, engine, editor_library_build_request(state)));
  test::step_until_built(state, engine);
  for (const std::string& e : state.messages.errors) MESSAGE("error: " << e);
  REQUIRE(state.spaces.size() == 1);
  REQUIRE_FALSE(state.settings.recent.empty());
  const std::string file = state.settings.recent.front();
  CHECK(file.rfind(kept + "/my_grabs-", 0) == 0);
  CHECK(state.messages.status.find("(kept as " + file + ")") != std::string::npos);
  Result<Space> reread = load_space(file);
  REQUIRE_MESSAGE(reread.ok(), reread.error());
  CHECK(reread->sample_count() == 40);
  CHECK(reread->clip_count() == 4);
  int left = 0, old_left = 0;
  for (const auto& e : std::filesystem::directory_iterator(kept)) {
    ++left;
    old_left += e.path().filename().string().rfind("old-", 0) == 0;
  }
  CHECK(left == kKeptBuiltSpaces);
  CHECK(old_left == kKeptBuiltSpaces - 1);
  CHECK_FALSE(std::filesystem::exists(kept + "/old-0.space"));  // the oldest went first
  CHECK(std::filesystem::exists(kept + "/old-11.space"));
  // Without a directory (scripted runs, tests) nothing is written.
  EditorState off;
  for (const LoadedClip& c : state.library.clips) editor_add_clips(off, engine, c.file);
  off.build.params = state.build.params;
  REQUIRE(editor_start_build(off, engine, editor_library_build_request(off)));
  test::step_until_built(off, engine);
  CHECK(off.spaces.size() == 1);
  for (const std::string& r : off.settings.recent) CHECK(r.find("/built/") == std::string::npos);
  CHECK(off.messages.status.find("kept") == std::string::npos);
  int after = 0;
  for (const auto& e : std::filesystem::directory_iterator(kept)) after += e.exists() ? 1 : 0;
  CHECK(after == kKeptBuiltSpaces);
}

TEST_CASE(
    "'use the active space's parameters' then Rebuild keeps every parameter (epsilon, passes)") {
  test::HeadlessImGui imgui;
  const Engine engine = make_core_engine();
  EditorState state;
  Result<std::vector<BuildRequest>> demo = demo_build_requests(kDemo);
  REQUIRE(demo.ok());
  BuildRequest req = (*demo)[0];  // the grabs
  req.name = "eps";
  req.params.neighbors = 0;
  req.params.epsilon = 1e6;  // every pair is a neighbour
  req.params.passes = 2;
  req.params.samples = 30;
  req.open_path.clear(), req.cache_path.clear(), req.demo = false;  // build it, keep nothing
  REQUIRE(editor_start_build(state, engine, req));
  test::step_until_built(state, engine);
  REQUIRE_MESSAGE(state.spaces.size() == 1,
                  (state.messages.errors.empty() ? "" : state.messages.errors.back()));
  state.build.params = editor_default_parameters();
  editor_use_active_space_parameters(state);
  CHECK(state.build.params.epsilon == 1e6);
  CHECK(state.build.params.passes == 2);
  REQUIRE(editor_start_build(state, engine, editor_rebuild_request(state)));
  test::step_until_built(state, engine);
  REQUIRE(state.spaces.size() == 1);  // the rebuild replaced it
  const auto* rebuilt = static_cast<const Space*>(state.spaces[0].view.engine_data.get());
  REQUIRE(rebuilt);
  CHECK(rebuilt->parameters.epsilon == 1e6);
  CHECK(rebuilt->parameters.passes == 2);
  CHECK(rebuilt->parameters.neighbors == 0);
  CHECK(rebuilt->parameters.samples == 30);
}

TEST_CASE("a reader's warning reaches the editor: listed clips and built spaces show it") {
  test::HeadlessImGui imgui;
  Engine engine = make_core_engine();
  EditorState state;
  // A demo grab whose header promises three more frames than follow: the reader keeps the
  // frames there are and warns, naming the file and the Frames: line.
  const std::string dir = test::temp_dir("ui_reader_notes");
  const std::string odd = dir + "/grab_high_center.bvh";
  Result<std::string> text = read_file(kDemo + "/grab/grab_high_center.bvh");
  REQUIRE(text.ok());
  const size_t at = text->find("Frames:");
  REQUIRE(at != std::string::npos);
  const size_t end = text->find('\n', at);
  const int frames = std::stoi(text->substr(at + 7, end - at - 7));
  const std::string changed =
      text->substr(0, at) + "Frames: " + std::to_string(frames + 3) + text->substr(end);
  REQUIRE(write_file_atomically(odd, changed).ok());
  int frames_line = 1;
  for (size_t i = 0; i < at; ++i) frames_line += changed[i] == '\n';
  const std::string expected = odd + ":" + std::to_string(frames_line) + ": Frames: says " +
                               std::to_string(frames + 3) + " but " + std::to_string(frames) +
                               " frame lines follow; loaded " + std::to_string(frames);

  editor_add_clips(state, engine, odd);
  for (const char* g : {"middle_center", "low_center"})
    editor_add_clips(state, engine, kDemo + "/grab/grab_" + g + ".bvh");
  REQUIRE(state.library.clips.size() == 3);
  REQUIRE(state.library.clips[0].notes.size() == 1);
  CHECK(state.library.clips[0].notes[0] == expected);
  REQUIRE(state.messages.notes.size() == 1);
  CHECK(state.messages.notes[0] == expected);
  CHECK(state.messages.errors.empty());

  state.messages.notes.clear();
  state.build.params.samples = 20;
  state.build.params.cycle = CycleMode::None;
  REQUIRE(editor_start_build(state, engine, editor_library_build_request(state)));
  test::step_until_built(state, engine);
  REQUIRE(state.spaces.size() == 1);
  CHECK(std::find(state.messages.notes.begin(), state.messages.notes.end(), expected) !=
        state.messages.notes.end());
  CHECK(std::find(state.log.lines.begin(), state.log.lines.end(), "note message=" + expected) !=
        state.log.lines.end());
}
