// Build: the engine's parameters, a build on a worker thread with progress and Cancel, and
// the residual-variance plot (the paper's Fig. 2c) of the last build.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/space/live_reembed.h"
#include "ui/actions/editor_actions.h"
#include "ui/panels/panels.h"

namespace manimo::ui {

ScreenRect plot_lines(const char* id, const std::vector<float>& values, float lo, float hi,
                      float width, float height) {
  const float w = width > 0 ? width : std::max(4.0f, ImGui::GetContentRegionAvail().x + width);
  ImGui::PlotLines(id, values.data(), static_cast<int>(values.size()), 0, nullptr, lo, hi,
                   ImVec2(w, height));
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return {a.x, a.y, b.x, b.y};
}

namespace {
// The last slider's frame (without its label).
ScreenRect last_slider_rect() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return {a.x, a.y, a.x + ImGui::CalcItemWidth(), b.y};
}

// The active space's k, lambda and N as sliders: every change re-embeds it on a worker from
// the samples it has (ui/actions/live_actions.cpp); the plot follows as results come.
void live_sliders(EditorState& state, const Engine& engine) {
  LoadedSpace* space = active_space(state);
  if (!space || !engine.live_reembed) return;
  editor_live_prepare(state, engine);  // ahead of the first change
  LiveRebuildState& live = state.live;
  int clips = 0;
  for (const PlotPoint& pt : space->view.points) clips += pt.kind == PointKind::SourceClip;
  const SpaceParameters& built =
      space->live_original ? space->live_original->view.params : space->view.params;
  const bool filter = built.passes == 1 && built.samples > clips;
  SpaceParameters p = live.params;
  bool changed = false;
  ImGui::TextWrapped("Live re-embedding: the plot follows the sliders");
  ImGui::PushItemWidth(160);
  int k = p.epsilon > 0 ? 0 : p.neighbors;
  if (ImGui::SliderInt("k (0 = auto)##live", &k, 0, 30)) {
    p.neighbors = k, p.epsilon = 0, changed = true;
  }
  live.slider_rects[0] = last_slider_rect();
  if (!filter) ImGui::BeginDisabled();
  float lambda = static_cast<float>(p.lambda);
  if (ImGui::SliderFloat("lambda##live", &lambda, 0.5f, 3.0f, "%.2f")) {
    p.lambda = std::round(lambda * 100.0) / 100.0, changed = true;
  }
  live.slider_rects[1] = last_slider_rect();
  int n = p.samples;
  if (ImGui::SliderInt("samples N##live", &n, clips,
                       std::max(clips + 1, live_pool_target(clips, built.samples)))) {
    p.samples = n, changed = true;
  }
  live.slider_rects[2] = last_slider_rect();
  if (!filter) {
    ImGui::EndDisabled();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("lambda and N re-filter the samples of a one-pass resampled build");
    ImGui::PopStyleColor();
  }
  ImGui::PopItemWidth();
  if (changed) editor_live_change(state, engine, p);
  // The sliders keep the samples; a full build at another k also resamples (PERFORMANCE.md).
  if (p.neighbors != built.neighbors || p.epsilon != built.epsilon) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped(
        "k re-embeds the samples made at the built k; a full build at this k "
        "also resamples (\"Rebuild at these values\")");
    ImGui::PopStyleColor();
  }
  if (editor_live_busy(state))
    ImGui::TextDisabled("re-embedding...");
  else if (live.updates > 0)
    ImGui::TextDisabled("last: %.0f ms from the slider to the plot", 1e3 * live.last_latency_s);
  if (!live.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", live.error.c_str());
    ImGui::PopStyleColor();
  }
  if (space->live_original) {
    if (ImGui::Button("Revert to the built space")) editor_live_revert(state, engine);
    ImGui::SameLine();
    if (ImGui::Button("Rebuild at these values")) editor_live_rebuild(state, engine);
  }
  ImGui::Separator();
}
}  // namespace

void build_panel(EditorState& state, const Engine& engine) {
  SpaceParameters& p = state.build.params;
  const bool running = state.build.job && build_job_running(*state.build.job);
  // The build in progress first: in a small window the parameters scroll, it stays in view.
  if (running) {
    BuildJob& job = *state.build.job;
    const std::string stage = build_job_stage(job);
    const float bar_w = std::max(60.0f, ImGui::GetContentRegionAvail().x - 80);
    const std::string overlay = progress_overlay(job.progress.load(), stage,
                                                 bar_w - 2 * ImGui::GetStyle().FramePadding.x - 8);
    ImGui::ProgressBar(static_cast<float>(job.progress.load()), ImVec2(bar_w, 0), overlay.c_str());
    ImGui::SameLine();
    if (job.cancel)
      ImGui::TextDisabled("cancelling");
    else if (ImGui::Button("Cancel"))
      editor_cancel_build(state);
    ImGui::Text("building %s", job.request.name.c_str());
    if (!state.build.queue.empty()) {
      ImGui::SameLine();
      ImGui::TextDisabled("(%zu more queued)", state.build.queue.size());
    }
    ImGui::Separator();
  }
  if (!running) live_sliders(state, engine);
  if (running) ImGui::BeginDisabled();
  ImGui::PushItemWidth(120);
  ImGui::InputInt("dims", &p.dims);
  ImGui::InputInt("neighbours (0 = auto)", &p.neighbors);
  ImGui::InputDouble("epsilon (0 = neighbours)", &p.epsilon, 0.1, 1.0, "%.3f");
  ImGui::InputInt("samples N", &p.samples, 100, 1000);
  ImGui::InputDouble("lambda", &p.lambda, 0.1, 0.5, "%.2f");
  ImGui::InputDouble("time limit (s)", &p.time_limit_s, 1, 10, "%.1f");
  ImGui::InputInt("frames L (0 = reference)", &p.frames);
  ImGui::InputInt("passes", &p.passes);
  // A joint whose blended path every blend keeps (RightHand for reaches; docs/control.md).
  char effector[64];
  std::snprintf(effector, sizeof effector, "%s", p.keep_effector.c_str());
  if (ImGui::InputText("keep effector (joint, empty: none)", effector, sizeof effector))
    p.keep_effector = effector;
  int cycle = p.cycle == CycleMode::Auto ? 0 : 1;
  ImGui::Combo("cycle", &cycle, "auto\0none\0");
  p.cycle = cycle == 0 ? CycleMode::Auto : CycleMode::None;
  int seed = static_cast<int>(p.seed);
  ImGui::InputInt("seed", &seed);
  p.seed = static_cast<std::uint64_t>(std::max(0, seed));
  ImGui::PopItemWidth();
  editor_clamp_build_parameters(p);
  if (active_space(state)) {
    if (ImGui::Button("Use the active space's parameters"))
      editor_use_active_space_parameters(state);
    ImGui::SameLine();
    if (ImGui::Button("Rebuild active space"))
      editor_start_build(state, engine, editor_rebuild_request(state));
  }
  if (running) ImGui::EndDisabled();
  const std::vector<double>& rv = state.build.last_residual_variance.empty() && active_space(state)
                                      ? active_space(state)->view.residual_variance
                                      : state.build.last_residual_variance;
  if (!rv.empty()) {
    ImGui::Separator();
    ImGui::TextUnformatted("Residual variance by dimension (Fig. 2c)");
    std::vector<float> values(rv.begin(), rv.end());
    const float top = std::max(0.05f, *std::max_element(values.begin(), values.end()) * 1.1f);
    state.residual_plot_rect = plot_lines("##rv", values, 0.0f, top, 0, 80);
    std::string line;
    char buf[400];
    for (size_t d = 0; d < rv.size(); ++d) {
      std::snprintf(buf, sizeof buf, "%sd=%zu: %.4f", d > 0 ? "  " : "", d + 1, rv[d]);
      line += buf;
    }
    ImGui::TextWrapped("%s", line.c_str());
    if (state.build.last_seconds > 0) ImGui::Text("last build: %.2f s", state.build.last_seconds);
  }
}

}  // namespace manimo::ui
