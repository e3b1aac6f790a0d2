// The Open / Save dialog: a modal window drawing the plain FileBrowser state
// (ui/model/file_browser.h); every decision is made there.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>

#include "ui/panels/panels.h"

namespace manimo::ui {

namespace {
bool key_pressed(ImGuiKey key) {
  const int index = ImGui::GetKeyIndex(key);
  return index >= 0 && ImGui::IsKeyPressed(index, false);
}

std::string size_text(std::uintmax_t bytes) {
  char buf[32];
  if (bytes >= 1024 * 1024)
    std::snprintf(buf, sizeof buf, "%.1f MB", bytes / (1024.0 * 1024.0));
  else
    std::snprintf(buf, sizeof buf, "%.1f kB", bytes / 1024.0);
  return buf;
}
}  // namespace

void file_dialog(FileBrowser& b) {
  const char* id = "##file_dialog";
  const bool open = ImGui::IsPopupOpen(id);
  if (!b.visible && !open) return;
  if (b.visible && !open) ImGui::OpenPopup(id);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 size(std::min(display.x - 20, std::max(560.0f, display.x * 0.7f)),
                    std::min(display.y - 20, std::max(400.0f, display.y * 0.7f)));
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(id, nullptr,
                              ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                  ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings))
    return;
  if (!b.visible) {  // hidden from outside (a test, a pick made elsewhere)
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  ImGui::TextUnformatted(b.title.c_str());
  ImGui::Separator();
  if (ImGui::Button("Up")) file_browser_up(b);
  ImGui::SameLine();
  ImGui::TextUnformatted(elide_middle(b.folder, ImGui::GetContentRegionAvail().x).c_str());
  if (!b.error.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", b.error.c_str());

  // The list leaves room for the hidden-files line, the name field and the buttons.
  const float below =
      ImGui::GetFrameHeightWithSpacing() * 2 + ImGui::GetTextLineHeightWithSpacing();
  int activate = -1;
  if (ImGui::BeginChild("entries", ImVec2(0, -below), true)) {
    if (b.entries.empty() && b.error.empty())
      ImGui::TextDisabled(b.hidden_files > 0 ? "no matching files here" : "empty folder");
    for (int i = 0; i < static_cast<int>(b.entries.size()); ++i) {
      const FileEntry& e = b.entries[i];
      const std::string label = e.is_folder ? e.name + "/" : e.name;
      ImGui::PushID(i);
      if (ImGui::Selectable(label.c_str(), b.selected == i,
                            ImGuiSelectableFlags_AllowDoubleClick)) {
        file_browser_select(b, i);
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) activate = i;
      }
      if (!e.is_folder) {
        ImGui::SameLine(ImGui::GetContentRegionMax().x - 70);
        ImGui::TextDisabled("%s", size_text(e.size_bytes).c_str());
      }
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
  if (activate >= 0) file_browser_activate(b, activate);
  if (b.hidden_files > 0) {
    std::string filter;
    for (const std::string& e : b.extensions) filter += (filter.empty() ? "" : " ") + e;
    ImGui::TextDisabled("%d other files not shown (showing %s)", b.hidden_files, filter.c_str());
  } else {
    ImGui::NewLine();
  }

  const bool save = b.mode == FileDialogMode::Save;
  const char* accept_label = save ? "Save" : "Open";
  const float buttons = button_width(accept_label) + button_width("Cancel") +
                        (b.pick_folders ? button_width("Open this folder") : 0) + 24;
  ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - buttons));
  if (b.focus_name) ImGui::SetKeyboardFocusHere();
  b.focus_name = false;
  const bool enter_in_field = ImGui::InputTextWithHint(
      "##name", save ? "file name, or a path" : "a file or folder path, or pick one above", &b.name,
      ImGuiInputTextFlags_EnterReturnsTrue);
  const bool field_active = ImGui::IsItemActive();
  ImGui::SameLine();
  bool accept = ImGui::Button(accept_label) || enter_in_field;
  // Enter and Escape work whether the field has the keyboard or not (Escape in the field
  // also ends the editing: one press closes the dialog).
  if (!field_active && !enter_in_field &&
      (key_pressed(ImGuiKey_Enter) || key_pressed(ImGuiKey_KeyPadEnter)))
    accept = true;
  bool pick_folder = false, cancel = false;
  if (b.pick_folders) {
    ImGui::SameLine();
    pick_folder = ImGui::Button("Open this folder");
  }
  ImGui::SameLine();
  cancel = ImGui::Button("Cancel") || key_pressed(ImGuiKey_Escape);
  if (cancel) {
    file_browser_cancel(b);
  } else if (pick_folder) {
    file_browser_pick_folder(b);
  } else if (accept) {
    // Still open (a folder was entered, or an error): the field keeps the keyboard.
    if (!file_browser_accept(b)) b.focus_name = true;
  }
  if (!b.visible) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace manimo::ui
