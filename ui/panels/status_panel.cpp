// The status bar (what was written where, the last action) with the error messages, and
// the F1 help overlay.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/model/shortcuts.h"
#include "ui/panels/panels.h"

namespace manimo::ui {

std::string elide_middle(const std::string& text, float width_px) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width_px || text.size() < 5) return text;
  // Keep equal parts of the head and the tail, as many characters as fit.
  for (size_t keep = text.size() - 1; keep >= 2; --keep) {
    const std::string s =
        text.substr(0, keep / 2) + "..." + text.substr(text.size() - keep + keep / 2);
    if (ImGui::CalcTextSize(s.c_str()).x <= width_px) return s;
  }
  return text.substr(0, 1) + "..." + text.substr(text.size() - 1);
}

std::string progress_overlay(double fraction, const std::string& stage, float width_px) {
  char head[16];
  std::snprintf(head, sizeof head, "%.0f%%",
                100 * std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0));
  if (stage.empty()) return head;
  const std::string with_gap = std::string(head) + "  ";
  return with_gap + elide_middle(stage, width_px - ImGui::CalcTextSize(with_gap.c_str()).x);
}

std::string status_text(const EditorState& state) {
  // The space on screen first: a message about another one (a background build, an
  // opened file) must not read as if it were the one shown.
  const LoadedSpace* shown = active_space(state);
  std::string text = shown ? "showing " + shown->view.name : std::string();
  if (shown && !shown->view.file.empty()) text += " (" + shown->view.file + ")";
  const std::string& m = state.messages.status;
  const std::string last = m.empty() ? "Ready. F1 shows the shortcuts." : m;
  return text.empty() ? last : text + "  |  " + last;
}

void status_bar(EditorState& state) {
  Messages& m = state.messages;
  if (!m.errors.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.4f, 1));
    ImGui::TextUnformatted(m.errors.back().c_str());
    ImGui::PopStyleColor();
    ImGui::SameLine();
    if (m.errors.size() > 1) {
      ImGui::TextDisabled("(+%zu more)", m.errors.size() - 1);
      if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        for (const std::string& e : m.errors) ImGui::TextUnformatted(e.c_str());
        ImGui::EndTooltip();
      }
      ImGui::SameLine();
    }
    if (ImGui::SmallButton("dismiss")) m.errors.clear();
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
  }
  if (!m.notes.empty()) {
    ImGui::TextDisabled("%zu note%s", m.notes.size(), m.notes.size() == 1 ? "" : "s");
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      for (const std::string& n : m.notes) ImGui::TextUnformatted(n.c_str());
      ImGui::EndTooltip();
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("clear notes")) m.notes.clear();
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
  }
  auto show_job = [&state](BuildJob& job) {
    ImGui::Text("%s %s", job.request.open_path.empty() ? "building" : "opening",
                job.request.name.c_str());
    ImGui::SameLine();
    // The bar is as wide as its text ("63%  ISOMAP of the dense samples"), within half the
    // bar's line; a stage too long for that loses its middle, never its ends.
    const float pad = 2 * ImGui::GetStyle().FramePadding.x + 8;
    const float room = std::max(100.0f, ImGui::GetContentRegionAvail().x * 0.5f);
    const std::string text =
        progress_overlay(job.progress.load(), build_job_stage(job), room - pad);
    const float width = std::clamp(ImGui::CalcTextSize(text.c_str()).x + pad, 100.0f, room);
    // A line of text high, not a frame: a framed widget overflows the 26 px status bar.
    ImGui::ProgressBar(static_cast<float>(job.progress.load()),
                       ImVec2(width, ImGui::GetTextLineHeight() + 4), text.c_str());
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    state.progress_rect = {a.x, a.y, b.x, b.y};
    state.progress_text = text;
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
  };
  state.progress_rect = {};
  state.progress_text.clear();
  if (state.build.job && build_job_running(*state.build.job)) show_job(*state.build.job);
  for (BackgroundBuild& b : state.build.background)
    if (build_job_running(*b.job)) show_job(*b.job);
  ImGui::TextUnformatted(status_text(state).c_str());
}

void help_overlay(EditorState& state) {
  if (!state.options.show_help) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (ImGui::Begin("Shortcuts (F1)", &state.options.show_help,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                       ImGuiWindowFlags_NoSavedSettings)) {
    for (const std::string& line : shortcut_help_lines()) ImGui::TextUnformatted(line.c_str());
    ImGui::Separator();
    ImGui::TextDisabled("Drop BVH files, folders or a space file onto the window to open them.");
  }
  ImGui::End();
}

}  // namespace manimo::ui
