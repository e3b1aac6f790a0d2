// The Open / Save dialog: its plain state (listing, filtering, navigating, picking) and the
// dialog drawn headless in the editor (Ctrl+O, typing, Enter, Escape, Save space as).
#include <doctest/doctest.h>
#include <imgui_internal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fake_engine.h"
#include "test_support.h"
#include "ui/model/file_browser.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;
namespace fs = std::filesystem;

namespace {
constexpr int kKeyEnter = 257, kKeyEscape = 256, kKeyKeypadEnter = 335;  // GLFW key codes

void touch(const std::string& path, const std::string& text = "x") { std::ofstream(path) << text; }

// a.bvh, B.BVH, c.space, notes.txt, .hidden.bvh, sub/ (with d.bvh), zdir/.
std::string sample_folder(const std::string& tag) {
  const std::string dir = temp_dir(tag);
  touch(dir + "/a.bvh", "HIERARCHY");
  touch(dir + "/B.BVH");
  touch(dir + "/c.space");
  touch(dir + "/notes.txt");
  touch(dir + "/.hidden.bvh");
  fs::create_directories(dir + "/sub");
  touch(dir + "/sub/d.bvh");
  fs::create_directories(dir + "/zdir");
  return dir;
}

std::vector<std::string> names(const FileBrowser& b) {
  std::vector<std::string> out;
  for (const FileEntry& e : b.entries) out.push_back(e.name + (e.is_folder ? "/" : ""));
  return out;
}

const std::vector<std::string> kOpenable = {".bvh", ".space"};

// Sets HOME for one test and puts it back.
struct HomeIs {
  std::string old;
  bool had = false;
  explicit HomeIs(const std::string& home) {
    if (const char* h = std::getenv("HOME")) old = h, had = true;
    setenv("HOME", home.c_str(), 1);
  }
  ~HomeIs() { had ? setenv("HOME", old.c_str(), 1) : unsetenv("HOME"); }
};
}  // namespace

TEST_CASE("the browser lists folders first, then the files the filter keeps") {
  const std::string dir = sample_folder("fb_list");
  FileBrowser b;
  b.extensions = kOpenable;
  REQUIRE(file_browser_list(b, dir));
  CHECK(b.error.empty());
  CHECK(names(b) == std::vector<std::string>{"sub/", "zdir/", "B.BVH", "a.bvh", "c.space"});
  CHECK(b.hidden_files == 1);  // notes.txt; dot files are not counted
  CHECK(b.entries[3].size_bytes == 9);
  b.extensions.clear();  // no filter: every file
  REQUIRE(file_browser_list(b, dir + "/"));
  CHECK(b.folder == dir);  // no trailing slash
  CHECK(names(b).size() == 6);
  CHECK(b.hidden_files == 0);
}

TEST_CASE("folders are entered and left; the root has no parent") {
  const std::string dir = sample_folder("fb_nav");
  FileBrowser b;
  b.extensions = kOpenable;
  REQUIRE(file_browser_list(b, dir));
  file_browser_activate(b, 0);  // sub/
  CHECK(b.folder == dir + "/sub");
  CHECK(names(b) == std::vector<std::string>{"d.bvh"});
  CHECK(b.visible == false);  // nothing was picked by entering a folder
  CHECK(b.chosen.empty());
  file_browser_up(b);
  CHECK(b.folder == dir);
  CHECK(names(b).size() == 5);
  REQUIRE(file_browser_list(b, "/"));
  file_browser_up(b);
  CHECK(b.folder == "/");
}

TEST_CASE("picking a file: select then accept, or activate; the dialog closes") {
  const std::string dir = sample_folder("fb_pick");
  FileBrowser b;
  file_browser_show(b, FileDialogMode::Open, "Open", dir, kOpenable, true);
  REQUIRE(b.visible);
  file_browser_select(b, 3);  // a.bvh
  CHECK(b.name == "a.bvh");
  CHECK(file_browser_accept(b));
  CHECK(b.chosen == dir + "/a.bvh");
  CHECK_FALSE(b.visible);

  file_browser_show(b, FileDialogMode::Open, "Open", dir, kOpenable, true);
  CHECK(b.chosen.empty());
  file_browser_activate(b, 4);  // double-click c.space
  CHECK(b.chosen == dir + "/c.space");
  CHECK_FALSE(b.visible);

  // Enter with a folder selected and nothing typed enters it.
  file_browser_show(b, FileDialogMode::Open, "Open", dir, kOpenable, true);
  file_browser_select(b, 0);
  CHECK(b.name.empty());
  CHECK_FALSE(file_browser_accept(b));
  CHECK(b.folder == dir + "/sub");
  CHECK(b.visible);
  // Nothing selected or typed: the folder shown is the pick (a folder of clips to build).
  CHECK(file_browser_accept(b));
  CHECK(b.chosen == dir + "/sub");
}

TEST_CASE("a typed or pasted path: a folder is shown, a file picked, a missing one refused") {
  const std::string dir = sample_folder("fb_typed");
  FileBrowser b;
  file_browser_show(b, FileDialogMode::Open, "Open", "/", kOpenable, true);
  b.name = "  '" + dir + "/sub/'  ";  // pasted with quotes, blanks and a trailing slash
  CHECK_FALSE(file_browser_accept(b));
  CHECK(b.folder == dir + "/sub");
  CHECK(b.name.empty());
  b.name = "../a.bvh";  // relative to the folder shown
  CHECK(file_browser_accept(b));
  CHECK(b.chosen == dir + "/a.bvh");

  file_browser_show(b, FileDialogMode::Open, "Open", dir, kOpenable, true);
  b.name = "nothing.bvh";
  CHECK_FALSE(file_browser_accept(b));
  CHECK(b.visible);
  CHECK(b.error == dir + "/nothing.bvh: no such file");

  const HomeIs home(dir);
  b.name = "~/sub";
  CHECK_FALSE(file_browser_accept(b));
  CHECK(b.folder == dir + "/sub");
  CHECK(typed_path("~") == dir);
  CHECK(typed_path("~/x.space") == dir + "/x.space");
  CHECK(typed_path("file:///tmp/a b.bvh\n") == "/tmp/a b.bvh");
  CHECK(typed_path(" \"rel/x.bvh\" ") == "rel/x.bvh");
  CHECK(typed_path("~user/x") == "~user/x");  // another user's home is left alone
}

TEST_CASE("save: a name without extension gets the filter's, a missing folder is refused") {
  const std::string dir = sample_folder("fb_save");
  FileBrowser b;
  file_browser_show(b, FileDialogMode::Save, "Save space as", dir, {".space"}, false, "walks");
  CHECK(names(b) == std::vector<std::string>{"sub/", "zdir/", "c.space"});
  CHECK(file_browser_accept(b));
  CHECK(b.chosen == dir + "/walks.space");
  file_browser_show(b, FileDialogMode::Save, "Save space as", dir, {".space"}, false, "c.space");
  CHECK(file_browser_accept(b));  // an existing file: the editor's save replaces it
  CHECK(b.chosen == dir + "/c.space");
  file_browser_show(b, FileDialogMode::Save, "Save space as", dir, {".space"}, false,
                    "no/such/x.space");
  CHECK_FALSE(file_browser_accept(b));
  CHECK(b.error == "cannot save " + dir + "/no/such/x.space: no folder " + dir + "/no/such");
  file_browser_show(b, FileDialogMode::Save, "Save space as", dir, {".space"}, false, "");
  CHECK_FALSE(file_browser_accept(b));
  CHECK(b.error == "type a file name to save as");
}

TEST_CASE("a folder that cannot be listed says why in one line") {
  const std::string dir = sample_folder("fb_unreadable");
  FileBrowser b;
  CHECK_FALSE(file_browser_list(b, dir + "/missing"));
  CHECK(b.error == "cannot open " + dir + "/missing: no such folder");
  CHECK(b.entries.empty());
  CHECK_FALSE(file_browser_list(b, dir + "/a.bvh"));
  CHECK(b.error == "cannot open " + dir + "/a.bvh: not a folder");
  // Up from a folder that is gone still works.
  file_browser_up(b);
  CHECK(b.folder == dir);
  CHECK(b.error.empty());
  // Opened on a missing folder: the current directory is shown, with the reason.
  file_browser_show(b, FileDialogMode::Open, "Open", dir + "/missing", kOpenable, true);
  CHECK(b.folder == fs::current_path().string());
  CHECK(b.error == "cannot open " + dir + "/missing: no such folder");
  if (geteuid() == 0) {
    MESSAGE("SKIPPED the permission case: root reads every folder");
  } else {
    fs::create_directories(dir + "/locked");
    fs::permissions(dir + "/locked", fs::perms::none);
    CHECK_FALSE(file_browser_list(b, dir + "/locked"));
    CHECK(b.error == "cannot open " + dir + "/locked: Permission denied");
    fs::permissions(dir + "/locked", fs::perms::owner_all);
  }
}

TEST_CASE("Escape or Cancel picks nothing") {
  const std::string dir = sample_folder("fb_cancel");
  FileBrowser b;
  file_browser_show(b, FileDialogMode::Open, "Open", dir, kOpenable, true);
  file_browser_select(b, 3);
  file_browser_cancel(b);
  CHECK_FALSE(b.visible);
  CHECK(b.chosen.empty());
}

// --- The dialog in the editor, headless.

namespace {
void map_keys() {
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Enter] = kKeyEnter;
  io.KeyMap[ImGuiKey_Escape] = kKeyEscape;
  io.KeyMap[ImGuiKey_KeyPadEnter] = kKeyKeypadEnter;
}
void type(const std::string& text) {
  for (char c : text) ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
}
// Frames until a text field has the keyboard (the dialog's name field is focused when it
// opens and after Enter entered a folder). At least one frame: io.WantTextInput still says
// true on the frame after Enter ended the editing.
void until_typing(EditorState& state, const Engine& engine) {
  for (int i = 0; i < 8; ++i) {
    editor_step(state, engine);
    if (ImGui::GetIO().WantTextInput && ImGui::GetActiveID() != 0) return;
  }
  FAIL("no text field took the keyboard");
}
}  // namespace

TEST_CASE_FIXTURE(FakeEditor, "Ctrl+O opens the dialog; a typed folder, then a file and Enter") {
  map_keys();
  const std::string dir = sample_folder("fb_editor_open");
  touch(dir + "/sub/walks.space", "space:walks\n");
  fake.opened = [](const std::string& stem) {
    SpaceView v;
    v.name = stem;
    v.points.push_back({0, 0, PointKind::SourceClip, -1});
    v.point_names.push_back("a");
    return v;
  };
  editor_init(state, Settings{}, false);
  editor_step(state, engine);
  editor_step(state, engine);
  editor_step(state, engine, {state.keys.key_o}, /*ctrl=*/true);
  REQUIRE(state.file_dialog.visible);
  until_typing(state, engine);
  type(dir + "/sub");
  editor_step(state, engine);
  editor_step(state, engine, {kKeyEnter});  // a folder: shown, not opened
  CHECK(state.file_dialog.visible);
  CHECK(state.file_dialog.folder == dir + "/sub");
  CHECK(state.spaces.empty());
  until_typing(state, engine);  // the field keeps the keyboard for the file name
  type("walks.space");
  editor_step(state, engine);
  editor_step(state, engine, {kKeyKeypadEnter});  // the keypad's Enter works too
  CAPTURE(state.file_dialog.name);
  CAPTURE(state.file_dialog.error);
  CHECK_FALSE(state.file_dialog.visible);
  REQUIRE(state.spaces.size() == 1);
  CHECK(state.spaces[0].view.file == dir + "/sub/walks.space");
  CHECK(state.library.path_input == dir + "/sub/walks.space");
  // Opened again, it starts in the folder of the last path.
  editor_step(state, engine, {state.keys.key_o}, true);
  CHECK(state.file_dialog.folder == dir + "/sub");
}

TEST_CASE_FIXTURE(FakeEditor, "Escape closes the dialog; shortcuts wait while it is open") {
  map_keys();
  const std::string dir = sample_folder("fb_editor_escape");
  editor_add_space(state, SpaceView{}, true);
  state.library.path_input = dir + "/a.bvh";
  editor_show_open_dialog(state);
  CHECK(state.file_dialog.folder == dir);
  editor_step(state, engine);
  editor_step(state, engine);
  // The field not focused: a key the plot uses does nothing while the dialog is up.
  ImGui::ClearActiveID();
  const bool playing = state.playback.playing;
  editor_step(state, engine, {kKeySpace});
  CHECK(state.playback.playing == playing);
  const SceneRequest shot = editor_step(state, engine, {state.keys.key_f12});  // F12 still works
  CHECK_FALSE(shot.screenshot_path.empty());
  editor_step(state, engine, {kKeyEscape});
  CHECK_FALSE(state.file_dialog.visible);
  editor_step(state, engine);
  CHECK(state.library.clips.empty());
  CHECK(fake.written.empty());
}

TEST_CASE_FIXTURE(FakeEditor, "Save space as: the dialog suggests NAME.space, Enter saves there") {
  map_keys();
  const std::string dir = sample_folder("fb_editor_save");
  SpaceView v;
  v.name = "grabs";
  v.file = dir + "/zdir/old.space";
  editor_add_space(state, v, true);
  editor_show_save_dialog(state);
  CHECK(state.file_dialog.folder == dir + "/zdir");
  CHECK(state.file_dialog.name == "grabs.space");
  until_typing(state, engine);
  editor_step(state, engine, {kKeyEnter});
  CHECK_FALSE(state.file_dialog.visible);
  REQUIRE(fake.written.size() == 1);
  CHECK(fake.written[0] == dir + "/zdir/grabs.space");
  CHECK(active_space(state)->view.file == dir + "/zdir/grabs.space");
}

TEST_CASE_FIXTURE(FakeEditor, "the path field opens '~/...' and pasted paths as a shell would") {
  map_keys();
  const std::string dir = sample_folder("fb_editor_tilde");
  const HomeIs home(dir);
  editor_init(state, Settings{}, false);
  editor_step(state, engine);
  editor_step(state, engine);
  state.want_open_field = true;
  until_typing(state, engine);
  type("~/sub ");  // typed with a stray blank
  editor_step(state, engine);
  editor_step(state, engine, {kKeyEnter});
  REQUIRE(state.library.clips.size() == 1);
  CHECK(state.library.clips[0].file == dir + "/sub/d.bvh");
  CHECK(state.messages.errors.empty());
}
