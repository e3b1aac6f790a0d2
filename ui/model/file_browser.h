// The Open / Save file dialog as plain data (Debian packages no ImGui file browser): the
// folder shown, its entries (folders first, then the files the filter keeps), the
// selection, the name field, and what the user picked. ui/panels/file_dialog.cpp draws it;
// every decision (listing, filtering, navigating, picking, Enter, Escape) is a function
// here, tested without a window. Valid when `folder` is absolute and lexically normal.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace manimo::ui {

enum class FileDialogMode { Open, Save };

struct FileEntry {
  std::string name;  // the entry's file name (no folder)
  bool is_folder = false;
  std::uintmax_t size_bytes = 0;  // files only
};

struct FileBrowser {
  bool visible = false;
  FileDialogMode mode = FileDialogMode::Open;
  std::string title;                    // "Open", "Save space as"
  std::string folder;                   // absolute
  std::vector<std::string> extensions;  // kept files, lower case with the dot (".bvh"); empty: all
  bool pick_folders = false;            // Open: a folder can be picked too ("Open this folder")
  std::vector<FileEntry> entries;
  int hidden_files = 0;     // files in the folder the filter left out (the dialog says so)
  int selected = -1;        // index into entries, -1 for none
  std::string name;         // the name field: a file name, or any path typed or pasted
  std::string error;        // why the folder could not be listed, or why a pick was refused
  std::string chosen;       // the path picked (absolute); the caller takes it and clears it
  bool focus_name = false;  // the panel focuses the name field on the next frame
};

// Shows the dialog on `folder` (made absolute; "" or unreadable: the current directory is
// tried) and lists it. `name`: the name field's first text (Save: the suggested file name).
void file_browser_show(FileBrowser& b, FileDialogMode mode, const std::string& title,
                       const std::string& folder, const std::vector<std::string>& extensions,
                       bool pick_folders, const std::string& name = "");
// Lists `folder` into entries (folders first, then files, each sorted by name; dot files
// left out). A folder that cannot be read leaves entries empty and `error` saying why:
// "cannot open /x: Permission denied". Returns whether it could be listed.
bool file_browser_list(FileBrowser& b, const std::string& folder);
// The parent folder (stays at "/").
void file_browser_up(FileBrowser& b);
// Selects entry `index`: a file's name goes to the name field.
void file_browser_select(FileBrowser& b, int index);
// Double-click or Enter on entry `index`: a folder is entered, a file picked.
void file_browser_activate(FileBrowser& b, int index);
// Enter in the dialog or its Open / Save button. The name field decides: a path to a folder
// (absolute, "~/...", or relative to the folder shown) is entered; a file path is picked
// (Open: it must exist; Save: its folder must exist). With the field empty: the selected
// entry is activated; Open with pick_folders and nothing selected picks the folder shown.
// Returns whether a path was picked (then `chosen` holds it and the dialog is hidden).
bool file_browser_accept(FileBrowser& b);
// Picks the folder shown (Open with pick_folders: "Open this folder").
bool file_browser_pick_folder(FileBrowser& b);
// Escape or Cancel: hides the dialog, picks nothing.
void file_browser_cancel(FileBrowser& b);

// Whether `file_name` passes the filter `extensions` (any case; empty keeps everything).
bool file_browser_keeps(const std::vector<std::string>& extensions, const std::string& file_name);
// A path as typed or pasted, as the shell would have given it: surrounding blanks and
// quotes removed (a path pasted from a terminal or a file manager, "file://" too), "~" and
// "~/..." expanded from $HOME. Relative paths stay relative.
std::string typed_path(const std::string& typed);
// typed_path made absolute (relative ones against `base`), "." and ".." resolved
// lexically, no trailing slash.
std::string file_browser_resolve(const std::string& typed, const std::string& base);

}  // namespace manimo::ui
