// The one fake engine the UI tests drive the editor with: the same hooks the core engine
// fills (ui/model/engine.h), recording every call. What each hook returns is a member a
// test may replace; the defaults are small and predictable (synthesis at p is a
// tiny_motion standing at p[0], sample i one standing at 100 i).
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/base/atomic_file.h"
#include "ui/model/engine.h"
#include "ui_test_harness.h"

namespace manimo::test {

struct FakeEngine {
  // One synthesis call: the full point, its first two coordinates (y = 0 in 1-D), and k.
  struct SynthCall {
    std::vector<double> point;
    double x = 0, y = 0;
    int k = 0;
  };
  std::vector<SynthCall> synth_calls;
  std::vector<int> preview_calls;    // sample_motion's points
  std::vector<std::string> written;  // write_bvh's and save_space's paths, in order
  bool fail_synthesis = false;       // synthesize returns "synthesis failed: test"
  std::vector<std::vector<double>> synth_points() const {
    std::vector<std::vector<double>> out;
    for (const SynthCall& c : synth_calls) out.push_back(c.point);
    return out;
  }

  // What synthesis and preview return.
  std::function<Motion(const ui::SpaceView&, const std::vector<double>& point)> synth_motion =
      [](const ui::SpaceView& space, const std::vector<double>& point) {
        return tiny_motion(space.frames > 0 ? space.frames : 20, point.empty() ? 0.0 : point[0]);
      };
  std::vector<int> neighbors{0, 1};
  std::vector<double> weights{0.75, 0.25};
  std::function<Motion(int point)> sample = [](int point) {
    return tiny_motion(20, 100.0 * point);
  };

  // Space files: save_space writes "space:NAME"; open_space reads such a file back as
  // `opened(stem)`, and refuses anything else as not a space file.
  std::function<ui::SpaceView(const std::string& stem)> opened;

  ui::Engine hooks() {
    ui::Engine e;
    e.synthesize = [this](const ui::SpaceView& space, const std::vector<double>& point,
                          int k) -> Result<SynthesisResult> {
      synth_calls.push_back(
          {point, point.empty() ? 0.0 : point[0], point.size() > 1 ? point[1] : 0.0, k});
      if (fail_synthesis) return Error{"synthesis failed: test"};
      SynthesisResult out;
      out.motion = synth_motion(space, point);
      out.neighbors = neighbors;
      out.weights = weights;
      return out;
    };
    e.sample_motion = [this](const ui::SpaceView&, int point) -> Result<Motion> {
      preview_calls.push_back(point);
      return sample(point);
    };
    e.write_bvh = [this](const std::string& path, const Motion&) -> Status {
      written.push_back(path);
      return ok_status();
    };
    e.save_space = [this](const ui::SpaceView& space, const std::string& path) -> Status {
      written.push_back(path);
      if (!opened) return ok_status();  // a test that does not read spaces back writes nothing
      return write_file_atomically(path, "space:" + space.name + "\n");
    };
    e.open_space = [this](const std::string& path) -> Result<ui::SpaceView> {
      Result<std::string> text = read_file(path);
      if (!opened || !text || text->rfind("space:", 0) != 0)
        return Error{path + ": not a Manimo space file (bad magic)"};
      return opened(std::filesystem::path(path).stem().string());
    };
    e.inspect_clip = [](const std::string& path) -> Result<ui::LoadedClip> {
      if (path.find("bad") != std::string::npos)
        return Error{path + ":3: unknown keyword 'HIERARCH'"};
      ui::LoadedClip clip;
      clip.name = "clip", clip.file = path, clip.frames = 40, clip.fps = 30, clip.joints = 3;
      return clip;
    };
    return e;
  }
};

// A headless editor on the fake engine: the fixture of the UI tests
// (TEST_CASE_FIXTURE(FakeEditor, "...")). Members in construction order: the ImGui context,
// the engine, then the state, so the state (and any job it runs) goes first.
struct FakeEditor {
  HeadlessImGui imgui;
  FakeEngine fake;
  ui::Engine engine = fake.hooks();
  ui::EditorState state;
};

}  // namespace manimo::test
