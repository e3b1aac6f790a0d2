// Builds from the editor's state: a rebuild after excluding clips, a cancel.
#include <doctest/doctest.h>

#include <filesystem>
#include <regex>

#include "test_support.h"
#include "ui/actions/space_cache.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

namespace {
// A space of `files` clips: label "left" for names with an l, "right" otherwise; labels
// listed in the order given.
SpaceView space_of(const std::vector<std::string>& files, std::vector<std::string> labels) {
  SpaceView v;
  v.name = "walks";
  v.frames = 10;
  v.labels = labels;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string lab = files[i].find('l') != std::string::npos ? "left" : "right";
    const auto it = std::find(labels.begin(), labels.end(), lab);
    const int label = it == labels.end() ? -1 : static_cast<int>(it - labels.begin());
    v.points.push_back({double(i), 0, PointKind::SourceClip, label});
    v.point_names.push_back(files[i]);
    ClipInfo c;
    c.name = files[i];
    c.file = files[i];
    v.clips.push_back(c);
  }
  return v;
}
}  // namespace

TEST_CASE("a rebuild without some clips keeps them listed, keeps label colours, drops pins") {
  HeadlessImGui imgui;
  Engine engine;
  std::vector<std::string> built_from;
  engine.build_space = [&](const BuildRequest& req, const BuildProgressFn&,
                           const std::atomic<bool>&) -> Result<SpaceView> {
    built_from = req.files;
    return space_of(req.files, {"right", "left"});  // the builder lists labels its own way
  };
  EditorState state;
  const std::vector<std::string> files = {"l1.bvh", "r1.bvh", "l2.bvh", "r2.bvh", "r3.bvh"};
  editor_add_space(state, space_of(files, {"left", "right"}), true);
  LoadedSpace& space = state.spaces[0];
  space.pins.push_back({"pin 1", {0.5, 0}, true, {}});
  space.view.clips[1].included = false;  // r1 and l2 left out
  space.view.clips[2].included = false;
  REQUIRE(editor_start_build(state, engine, editor_rebuild_request(state)));
  step_until_built(state, engine);
  REQUIRE(state.spaces.size() == 1);
  CHECK(built_from == std::vector<std::string>{"l1.bvh", "r2.bvh", "r3.bvh"});
  const SpaceView& v = state.spaces[0].view;
  REQUIRE(v.clips.size() == 5);  // the two left out are still there, unticked
  int included = 0;
  for (const ClipInfo& c : v.clips) included += c.included;
  CHECK(included == 3);
  CHECK(v.labels == std::vector<std::string>{"left", "right"});  // same index, same colour
  CHECK(v.points[0].label == 0);                                 // l1: left
  CHECK(v.points[1].label == 1);                                 // r2: right
  CHECK(state.spaces[0].pins.empty());  // the old embedding's coordinates mean nothing here
}

TEST_CASE("a kept build's file name has one time stamp, also when rebuilt from a kept build") {
  const std::time_t t = 1700000000;
  const std::string first = built_space_path("/tmp/kept", "walks", t);
  const std::regex one_stamp("/tmp/kept/walks-[0-9]{8}-[0-9]{6}\\.space");
  CHECK(std::regex_match(first, one_stamp));
  const std::string stem = std::filesystem::path(first).stem().string();  // the opened name
  CHECK(std::regex_match(built_space_path("/tmp/kept", stem, t + 60), one_stamp));
}

TEST_CASE("a cancelled build says cancelled, not failed, and logs the cancel") {
  HeadlessImGui imgui;
  Engine engine;
  std::atomic<bool> started{false};
  engine.build_space = [&](const BuildRequest&, const BuildProgressFn&,
                           const std::atomic<bool>& cancel) -> Result<SpaceView> {
    started = true;
    while (!cancel) std::this_thread::yield();
    return Error{"resampling stopped"};  // any error on the way out of a cancelled build
  };
  EditorState state;
  editor_add_space(state, space_of({"a", "b", "c"}, {}), true);
  state.messages.errors.push_back("build failed: an earlier one");
  REQUIRE(editor_start_build(state, engine, editor_rebuild_request(state)));
  while (!started) std::this_thread::yield();
  editor_cancel_build(state);
  step_until_built(state, engine);
  CHECK(state.messages.status == "build of walks cancelled");
  CHECK(state.log.lines.back() == "cancel name=walks");
  CHECK(state.messages.errors.size() == 1);  // no new error
  // The next build that works clears the stale failure.
  engine.build_space = [](const BuildRequest& req, const BuildProgressFn&,
                          const std::atomic<bool>&) -> Result<SpaceView> {
    return space_of(req.files, {});
  };
  REQUIRE(editor_start_build(state, engine, editor_rebuild_request(state)));
  step_until_built(state, engine);
  CHECK(state.messages.errors.empty());
}

TEST_CASE(
    "quitting stops every job: a running build that only ends when cancelled, and the queue") {
  Engine engine;
  std::atomic<int> started{0};
  engine.build_space = [&](const BuildRequest&, const BuildProgressFn&,
                           const std::atomic<bool>& cancel) -> Result<SpaceView> {
    ++started;
    while (!cancel) std::this_thread::yield();
    return Error{"cancelled"};
  };
  EditorState state;
  editor_add_space(state, space_of({"a", "b", "c"}, {}), true);
  REQUIRE(editor_start_build(state, engine, editor_rebuild_request(state)));
  while (started == 0) std::this_thread::yield();
  editor_stop_jobs(state);  // returns only once the worker has seen the cancel and ended
  REQUIRE(state.build.job);
  CHECK_FALSE(build_job_running(*state.build.job));
  CHECK(state.build.queue.empty());
  CHECK(started == 1);
}
