// Pinning and exporting: the current motion, the pinned points, an N x M grid.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "ui/actions/editor_actions.h"

namespace manimo::ui {

namespace fs = std::filesystem;

void editor_pin_current(EditorState& state) {
  LoadedSpace* space = active_space(state);
  if (!space || !state.synth.active) {
    editor_error(state, "nothing to pin: click in the plot to synthesise a motion first");
    return;
  }
  int n = static_cast<int>(space->pins.size()) + 1;
  auto taken = [&](const std::string& s) {
    return std::any_of(space->pins.begin(), space->pins.end(),
                       [&](const PinnedPoint& p) { return p.name == s; });
  };
  while (taken("pin " + std::to_string(n))) ++n;
  space->pins.push_back({"pin " + std::to_string(n), state.synth.at, true,
                         state.synth.point.size() > 2 ? state.synth.point : std::vector<double>{}});
  log_line(state.log, "pin name=" + space->pins.back().name + " x=" + log_number(state.synth.at.x) +
                          " y=" + log_number(state.synth.at.y));
  editor_status(state, "pinned " + space->pins.back().name);
}

std::string file_stem_for(const std::string& name) {
  std::string out;
  for (char c : name)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  while (!out.empty() && out.front() == '.') out.erase(out.begin());
  return out.empty() ? "unnamed" : out;
}

namespace {
bool write_motion(EditorState& state, const Engine& engine, const std::string& path,
                  const Motion& motion) {
  if (!engine.write_bvh) {
    editor_error(state, "BVH export is not available in this build of the editor");
    return false;
  }
  const Status written = engine.write_bvh(path, motion);
  if (!written) {
    editor_error(state, written.error());
    return false;
  }
  log_export(state.log, path);
  return true;
}

bool make_dir(EditorState& state, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    editor_error(state, dir + ": cannot create the folder: " + ec.message());
    return false;
  }
  return true;
}

// Synthesises at the full point `point` without touching the playing motion (batch export).
Result<Motion> synthesize_for_export(EditorState& state, const Engine& engine,
                                     const std::vector<double>& point) {
  LoadedSpace* space = active_space(state);
  if (!space) return Error{"no space is loaded"};
  Result<SynthesisResult> out =
      engine_synthesize(engine, space->view, point, std::max(1, state.options.neighbors_k));
  if (!out) return Error{out.error()};
  return std::move(out.value().motion);
}

// A plot position's full point in the active space's projection.
std::vector<double> point_at(EditorState& state, Vec2d at) {
  const LoadedSpace* space = active_space(state);
  return space ? space_point_at(space->view, space->plot.axes, at) : std::vector<double>{};
}
}  // namespace

std::string editor_output_path(const EditorState& state, const std::string& name) {
  if (name.empty()) return name;
  fs::path p(name);
  if (p.is_relative() && !state.settings.export_dir.empty())
    p = fs::path(state.settings.export_dir) / p;
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec);
  return (ec ? p : absolute).lexically_normal().string();
}

bool editor_export_current(EditorState& state, const Engine& engine, const std::string& name) {
  const std::string path = editor_output_path(state, name);
  if (!state.synth.active) {
    editor_error(state, "nothing to export: click in the plot to synthesise a motion first");
    return false;
  }
  if (path.empty()) {
    editor_error(state, "export: type a file name first");
    return false;
  }
  if (!write_motion(state, engine, path, state.synth.output.motion)) return false;
  editor_status(state, "wrote " + path);
  return true;
}

int editor_export_pinned(EditorState& state, const Engine& engine, const std::string& name) {
  const std::string dir = editor_output_path(state, name);
  LoadedSpace* space = active_space(state);
  if (!space || space->pins.empty()) {
    editor_error(state, "no pinned points to export: pin a point with P or the Pin button");
    return 0;
  }
  if (!make_dir(state, dir)) return 0;
  int written = 0;
  for (const PinnedPoint& pin : std::vector<PinnedPoint>(space->pins)) {
    if (!pin.selected) continue;
    Result<Motion> m = synthesize_for_export(
        state, engine, pin.coords.empty() ? point_at(state, pin.at) : pin.coords);
    if (!m) {
      editor_error(state, pin.name + ": " + m.error());
      continue;
    }
    written += write_motion(state, engine,
                            (fs::path(dir) / (file_stem_for(pin.name) + ".bvh")).string(), *m);
  }
  editor_status(state, "wrote " + std::to_string(written) + " pinned motions to " + dir);
  return written;
}

std::vector<Vec2d> export_grid_points(const SpaceView& space, int n, int m, PlotAxes axes) {
  std::vector<Vec2d> out;
  if (n < 1 || m < 1) return out;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  bool any_source = std::any_of(space.points.begin(), space.points.end(),
                                [](const PlotPoint& p) { return p.kind == PointKind::SourceClip; });
  const std::vector<Vec2d> positions = plot_positions(space, axes);
  for (size_t i = 0; i < space.points.size(); ++i) {
    if (any_source && space.points[i].kind != PointKind::SourceClip) continue;
    const Vec2d p = positions[i];
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  if (!(x1 >= x0)) return out;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < m; ++c) {
      const double fx = m == 1 ? 0.5 : static_cast<double>(c) / (m - 1);
      const double fy = n == 1 ? 0.5 : static_cast<double>(r) / (n - 1);
      out.push_back({x0 + fx * (x1 - x0), y0 + fy * (y1 - y0)});
    }
  return out;
}

int editor_export_grid(EditorState& state, const Engine& engine, const std::string& name, int n,
                       int m) {
  const std::string dir = editor_output_path(state, name);
  LoadedSpace* space = active_space(state);
  if (!space) {
    editor_error(state, "no space is loaded");
    return 0;
  }
  if (n < 1 || m < 1 || n * m > 400) {
    editor_error(state, "grid export: N and M must be 1 or more, at most 400 motions in all");
    return 0;
  }
  if (!make_dir(state, dir)) return 0;
  const std::vector<Vec2d> points = export_grid_points(space->view, n, m, space->plot.axes);
  int written = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    Result<Motion> mo = synthesize_for_export(state, engine, point_at(state, points[i]));
    if (!mo) {
      editor_error(state, mo.error());
      continue;
    }
    const std::string name = "grid_" + std::to_string(i / m) + "_" + std::to_string(i % m) + ".bvh";
    written += write_motion(state, engine, (fs::path(dir) / name).string(), *mo);
  }
  editor_status(state, "wrote " + std::to_string(written) + " grid motions to " + dir);
  return written;
}

int editor_export_strip(EditorState& state, const Engine& engine, const std::string& name) {
  const std::string dir = editor_output_path(state, name);
  if (!state.strip.active || state.strip.motions.empty()) {
    editor_error(state, "no strip to export: shift-drag a line in the plot first");
    return 0;
  }
  if (dir.empty()) {
    editor_error(state, "strip export: type a folder name first");
    return 0;
  }
  if (!make_dir(state, dir)) return 0;
  int written = 0;
  const std::vector<Motion> motions = state.strip.motions;  // write_motion may show errors
  for (size_t i = 0; i < motions.size(); ++i) {
    char file[32];
    std::snprintf(file, sizeof file, "strip_%02zu.bvh", i);  // as `manimo strip` names them
    written += write_motion(state, engine, (fs::path(dir) / file).string(), motions[i]);
  }
  editor_status(state, "wrote " + std::to_string(written) + " strip motions to " + dir);
  return written;
}

}  // namespace manimo::ui
