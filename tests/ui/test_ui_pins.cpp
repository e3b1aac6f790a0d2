// Pins persisted per space file (ui/model/pin_store.h): the store's format and keys, and the
// editor driven headlessly: pin, close, reopen the same file -> the pins are back.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "core/base/atomic_file.h"
#include "fake_engine.h"
#include "test_support.h"
#include "ui/actions/editor_actions.h"
#include "ui/model/pin_store.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;
namespace fs = std::filesystem;

namespace {

SpaceView small_space(const std::string& name) {
  SpaceView v;
  v.name = name;
  v.frames = 20;
  const double xy[4][2] = {{-1, -1}, {1, -1}, {0, 1}, {0, 0}};
  for (int i = 0; i < 4; ++i) {
    v.points.push_back(
        {xy[i][0], xy[i][1], i < 3 ? PointKind::SourceClip : PointKind::DenseSample, 0});
    v.point_names.push_back("p" + std::to_string(i));
  }
  return v;
}

// A session of the editor with persisted pins; destroying it is closing the editor.
struct Session {
  FakeEngine fake;
  Engine engine;
  EditorState state;
  explicit Session(const std::string& pins) {
    fake.opened = small_space;  // space "files" are text files starting with "space:"
    fake.neighbors = {0};
    fake.weights = {1.0};
    engine = fake.hooks();
    state.pins_path = pins;
  }
  void frame(std::vector<int> keys = {}) { editor_step(state, engine, std::move(keys)); }
  // Synthesises at `at` and presses P (after a frame without it, so ImGui sees a press).
  void pin_at(Vec2d at) {
    REQUIRE(editor_synthesize_at(state, engine, at, false));
    frame();
    frame({state.keys.key_p});
  }
  LoadedSpace& space() { return *active_space(state); }
};

std::string write_space_file(const std::string& path, const std::string& body) {
  REQUIRE(write_file_atomically(path, "space:" + body + "\n").ok());
  return path;
}

}  // namespace

TEST_CASE("pin store: JSON round trip keeps names, coordinates, selection and keys") {
  PinStore store;
  const SpaceFileKey a{"/data/walks.manimo", 2048, 0x0123456789abcdefull};
  const SpaceFileKey b{"/data/grabs.manimo", 7, 0xffffffffffffffffull};
  pin_store_set(store, a, {{"pin 1", {0.125, -2.5}, true}, {"reach/high", {1e-3, 3.0}, false}});
  pin_store_set(store, b, {{"x", {-7, 0}, true}});
  const std::string json = pin_store_to_json(store);
  CHECK(json.find("\"fnv1a64\": \"0123456789abcdef\"") != std::string::npos);
  Result<PinStore> back = pin_store_from_json(json, "pins.json");
  REQUIRE(back.ok());
  REQUIRE(back->spaces.size() == 2);
  const std::vector<PinnedPoint>* pa = pin_store_find(*back, a);
  REQUIRE(pa != nullptr);
  REQUIRE(pa->size() == 2);
  CHECK((*pa)[0] == PinnedPoint{"pin 1", {0.125, -2.5}, true});
  CHECK((*pa)[1] == PinnedPoint{"reach/high", {1e-3, 3.0}, false});
  const std::vector<PinnedPoint>* pb = pin_store_find(*back, b);
  REQUIRE(pb != nullptr);
  CHECK(pb->at(0).at.x == -7);
  CHECK(pin_store_find(*back, b)->size() == 1);
}

TEST_CASE("pin store: a key matches only the same path, size and checksum") {
  PinStore store;
  const SpaceFileKey k{"/s.manimo", 100, 42};
  pin_store_set(store, k, {{"pin 1", {1, 2}, true}});
  CHECK(pin_store_find(store, k) != nullptr);
  CHECK(pin_store_find(store, {"/s.manimo", 101, 42}) == nullptr);  // rebuilt: other size
  CHECK(pin_store_find(store, {"/s.manimo", 100, 43}) == nullptr);  // rebuilt: other bytes
  CHECK(pin_store_find(store, {"/t.manimo", 100, 42}) == nullptr);  // another file
  // Setting pins for a new version of the same path replaces the old entry ...
  pin_store_set(store, {"/s.manimo", 200, 7}, {{"pin 9", {3, 4}, true}});
  REQUIRE(store.spaces.size() == 1);
  CHECK(pin_store_find(store, k) == nullptr);
  // ... and no pins removes it.
  pin_store_set(store, {"/s.manimo", 200, 7}, {});
  CHECK(store.spaces.empty());
}

TEST_CASE("pin store: corrupt or malformed files are one line naming the file") {
  auto error_of = [](const std::string& text) {
    return pin_store_from_json(text, "/c/pins.json").error();
  };
  CHECK(error_of("{truncated") == "/c/pins.json: not a JSON object; saved pins ignored");
  CHECK(error_of("[1, 2]") == "/c/pins.json: not a JSON object; saved pins ignored");
  CHECK(error_of(R"({"spaces": []})") ==
        "/c/pins.json: the file: 'version' is missing; saved pins ignored");
  CHECK(error_of(R"({"version": 2, "spaces": []})") ==
        "/c/pins.json: version 2 is not supported (this editor reads 1); saved pins ignored");
  CHECK(error_of(R"({"version": 1, "spaces": {}})") ==
        "/c/pins.json: 'spaces' is not an array; saved pins ignored");
  CHECK(
      error_of(
          R"({"version": 1, "spaces": [{"path": "/a", "size_bytes": 1, "fnv1a64": "xyz", "pins": []}]})") ==
      "/c/pins.json: spaces[0]: 'fnv1a64' is not 16 lower-case hex digits; saved pins ignored");
  CHECK(
      error_of(
          R"({"version": 1, "spaces": [{"path": "/a", "size_bytes": -1, "fnv1a64": "0000000000000001", "pins": []}]})") ==
      "/c/pins.json: spaces[0]: 'size_bytes' is not a byte count; saved pins ignored");
  CHECK(
      error_of(
          R"({"version": 1, "spaces": [{"path": "/a", "size_bytes": 1, "fnv1a64": "0000000000000001",
                     "pins": [{"name": "p", "x": "left", "y": 0}]}]})") ==
      "/c/pins.json: spaces[0].pins[0]: 'x' and 'y' must be numbers; saved pins ignored");
  CHECK(
      error_of(
          R"({"version": 1, "spaces": [{"path": "/a", "size_bytes": 1, "fnv1a64": "0000000000000001",
                     "pins": [{"x": 1, "y": 0}]}]})") ==
      "/c/pins.json: spaces[0].pins[0]: 'name' is missing; saved pins ignored");
  // A missing file is no pins, not an error.
  Result<PinStore> missing = load_pin_store(temp_dir("ui_pins_missing") + "/none/pins.json");
  REQUIRE(missing.ok());
  CHECK(missing->spaces.empty());
}

TEST_CASE("space file keys: absolute path, size and FNV-1a 64 of the bytes") {
  const std::string dir = temp_dir("ui_pins_key");
  REQUIRE(write_file_atomically(dir + "/a.manimo", "a").ok());
  Result<SpaceFileKey> k = space_file_key(dir + "/a.manimo");
  REQUIRE(k.ok());
  CHECK(k->path == fs::weakly_canonical(dir + "/a.manimo").string());
  CHECK(k->size_bytes == 1);
  CHECK(k->checksum == 0xaf63dc4c8601ec8cull);  // FNV-1a 64 of "a" (published test vector)
  // The same file through a relative path with ".." has the same key.
  const fs::path old_cwd = fs::current_path();
  fs::create_directories(dir + "/sub");
  fs::current_path(dir + "/sub");
  Result<SpaceFileKey> relative = space_file_key("../a.manimo");
  fs::current_path(old_cwd);
  REQUIRE(relative.ok());
  CHECK(*relative == *k);
  // Rewritten with other bytes of the same length: same path and size, other checksum.
  REQUIRE(write_file_atomically(dir + "/a.manimo", "b").ok());
  Result<SpaceFileKey> rewritten = space_file_key(dir + "/a.manimo");
  REQUIRE(rewritten.ok());
  CHECK(rewritten->size_bytes == 1);
  CHECK(rewritten->checksum != k->checksum);
  CHECK_FALSE(space_file_key(dir + "/missing.manimo").ok());
}

TEST_CASE("pins.json lives beside settings.json: XDG_CONFIG_HOME, else ~/.config") {
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string saved_xdg = old_xdg ? old_xdg : "";
  setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  CHECK(pins_path() == "/tmp/xdg-test/manimo/pins.json");
  setenv("XDG_CONFIG_HOME", "", 1);  // empty counts as unset, as the XDG spec says
  const char* home = std::getenv("HOME");
  if (home && *home) CHECK(pins_path() == std::string(home) + "/.config/manimo/pins.json");
  if (old_xdg)
    setenv("XDG_CONFIG_HOME", saved_xdg.c_str(), 1);
  else
    unsetenv("XDG_CONFIG_HOME");
}

TEST_CASE("pin, close, reopen the same space file: the pins are back; another space has none") {
  HeadlessImGui imgui;
  const std::string dir = temp_dir("ui_pins_editor");
  const std::string pins = dir + "/config/manimo/pins.json";
  const std::string walks = write_space_file(dir + "/walks.manimo", "walks");
  const std::string grabs = write_space_file(dir + "/grabs.manimo", "grabs");
  {
    Session s(pins);
    REQUIRE(editor_open_space(s.state, s.engine, walks));
    CHECK(s.state.messages.status == "opened " + walks);  // nothing to restore yet
    s.frame();
    s.pin_at({0.25, -0.5});
    s.pin_at({-0.75, 0.125});
    REQUIRE(s.space().pins.size() == 2);
    s.space().pins[1].name = "reach";  // edited in the Export panel ...
    s.space().pins[0].selected = false;
    s.frame();  // ... and written at the end of the frame
    REQUIRE(fs::exists(pins));
  }  // the editor closes
  {
    Session s(pins);
    REQUIRE(editor_open_space(s.state, s.engine, walks));
    CHECK(s.state.messages.status == "opened " + walks + " (2 pins restored)");
    const std::vector<PinnedPoint>& p = s.space().pins;
    REQUIRE(p.size() == 2);
    CHECK(p[0] == PinnedPoint{"pin 1", {0.25, -0.5}, false});
    CHECK(p[1] == PinnedPoint{"reach", {-0.75, 0.125}, true});
    // Pinning goes on after the restored ones ("pin N" counts from the number of pins).
    s.frame();
    s.pin_at({0.5, 0.5});
    CHECK(s.space().pins.back().name == "pin 3");
    // Another space file has none of them.
    REQUIRE(editor_open_space(s.state, s.engine, grabs));
    CHECK(s.space().pins.empty());
    CHECK(s.state.messages.status == "opened " + grabs);
    CHECK(s.state.messages.errors.empty());
  }
  {
    Session s(pins);  // the third pin of walks was kept too; deleting one is kept as well
    REQUIRE(editor_open_space(s.state, s.engine, walks));
    REQUIRE(s.space().pins.size() == 3);
    s.space().pins.erase(s.space().pins.begin());
    s.frame();
  }
  Session s(pins);
  REQUIRE(editor_open_space(s.state, s.engine, walks));
  REQUIRE(s.space().pins.size() == 2);
  CHECK(s.space().pins[0].name == "reach");
  CHECK(s.state.messages.status == "opened " + walks + " (2 pins restored)");
}

TEST_CASE("a space file rebuilt at the same path does not get the old file's pins") {
  HeadlessImGui imgui;
  const std::string dir = temp_dir("ui_pins_rebuilt");
  const std::string pins = dir + "/pins.json";
  const std::string walks = write_space_file(dir + "/walks.manimo", "walks version 1");
  {
    Session s(pins);
    REQUIRE(editor_open_space(s.state, s.engine, walks));
    s.frame();
    s.pin_at({0.25, 0.25});
  }
  write_space_file(walks, "walks version 2");  // same path, rebuilt
  Session s(pins);
  REQUIRE(editor_open_space(s.state, s.engine, walks));
  CHECK(s.space().pins.empty());
  CHECK(s.state.messages.status == "opened " + walks);
}

TEST_CASE("a corrupt pins file: one clear message, no pins, no crash; the next pin replaces it") {
  HeadlessImGui imgui;
  const std::string dir = temp_dir("ui_pins_corrupt");
  const std::string pins = dir + "/pins.json";
  const std::string walks = write_space_file(dir + "/walks.manimo", "walks");
  REQUIRE(write_file_atomically(pins, "{\"version\": 1, \"spaces\": [{\"path\": ").ok());
  {
    Session s(pins);
    REQUIRE(editor_open_space(s.state, s.engine, walks));
    CHECK(s.space().pins.empty());
    REQUIRE(s.state.messages.errors.size() == 1);
    CHECK(s.state.messages.errors[0] == pins + ": not a JSON object; saved pins ignored");
    CHECK(s.state.log.lines.back() ==
          "error message=" + pins + ": not a JSON object; saved pins ignored");
    CHECK(s.state.messages.status == "opened " + walks);
    s.frame();
    s.frame();  // no pin change: the corrupt file is left as it is
    CHECK(read_file(pins).value().rfind("{\"version\": 1, \"spaces\": [{\"path\": ", 0) == 0);
    s.pin_at({0.5, -0.25});
  }
  REQUIRE(load_pin_store(pins).ok());  // replaced by a valid file holding the new pin
  Session s(pins);
  REQUIRE(editor_open_space(s.state, s.engine, walks));
  REQUIRE(s.space().pins.size() == 1);
  CHECK(s.space().pins[0].at.x == 0.5);
  CHECK(s.state.messages.errors.empty());
}

TEST_CASE("pins made before saving a space persist under the saved file") {
  HeadlessImGui imgui;
  const std::string dir = temp_dir("ui_pins_save");
  const std::string pins = dir + "/pins.json";
  const std::string saved = dir + "/built.manimo";
  {
    Session s(pins);
    editor_add_space(s.state, small_space("built"), true);  // built in this session: no file
    s.frame();
    s.pin_at({0.1, 0.2});
    CHECK_FALSE(fs::exists(pins));  // nothing to key it by yet
    REQUIRE(editor_save_space(s.state, s.engine, saved));
    s.frame();
    CHECK(fs::exists(pins));
  }
  Session s(pins);
  REQUIRE(editor_open_space(s.state, s.engine, saved));
  REQUIRE(s.space().pins.size() == 1);
  CHECK(s.space().pins[0] == PinnedPoint{"pin 1", {0.1, 0.2}, true});
}

TEST_CASE("a space opened on the worker (the demo's start-up spaces) keeps pins by its file") {
  HeadlessImGui imgui;
  const std::string dir = temp_dir("ui_pins_worker");
  const std::string pins = dir + "/pins.json";
  const std::string cached = write_space_file(dir + "/walk-0123.space", "walk");
  auto open_on_worker = [&](Session& s) {
    BuildRequest r;
    r.name = "walk";
    r.open_path = cached;
    r.demo = true;
    editor_queue_build(s.state, std::move(r));
    step_until_built(s.state, s.engine);
    REQUIRE_FALSE(editor_builds_pending(s.state));
    REQUIRE(active_space(s.state) != nullptr);
    CHECK(s.space().view.file.empty());  // Ctrl+S still asks for the user's own path
  };
  {
    Session s(pins);
    open_on_worker(s);
    s.pin_at({0.5, -0.5});
  }
  Session s(pins);
  open_on_worker(s);
  REQUIRE(s.space().pins.size() == 1);
  CHECK(s.space().pins[0] == PinnedPoint{"pin 1", {0.5, -0.5}, true});
}

TEST_CASE("without a pins path (scripted runs, other tests) nothing is read or written") {
  HeadlessImGui imgui;
  const std::string dir = temp_dir("ui_pins_off");
  const std::string walks = write_space_file(dir + "/walks.manimo", "walks");
  Session s("");
  REQUIRE(editor_open_space(s.state, s.engine, walks));
  s.frame();
  s.pin_at({0.5, 0.5});
  CHECK(s.space().pins.size() == 1);
  CHECK(s.space().pins_key.path.empty());
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  CHECK(files == 1);  // only the space file
}

TEST_CASE("an unwritable pins location is one message per change, and the pins stay") {
  HeadlessImGui imgui;
  const std::string dir = temp_dir("ui_pins_unwritable");
  const std::string walks = write_space_file(dir + "/walks.manimo", "walks");
  REQUIRE(write_file_atomically(dir + "/blocker", "a file where a directory should be").ok());
  Session s(dir + "/blocker/pins.json");
  REQUIRE(editor_open_space(s.state, s.engine, walks));
  s.frame();
  s.pin_at({0.5, 0.5});
  s.frame();
  s.frame();
  CHECK(s.space().pins.size() == 1);
  REQUIRE(s.state.messages.errors.size() == 1);
  CHECK(s.state.messages.errors[0].find(dir + "/blocker/pins.json") == 0);
  CHECK(s.state.messages.errors[0].find("; pins are not saved") != std::string::npos);
}

TEST_CASE("a space opened from a path that is not UTF-8: P pins, the pins persist and return") {
  HeadlessImGui imgui;
  const std::string dir = temp_dir("ui_pins_latin1");
  const std::string pins = dir + "/config/manimo/pins.json";
  const std::string walks = write_space_file(dir + "/caf\xE9 walks.manimo", "walks");
  {
    Session s(pins);
    REQUIRE(editor_open_space(s.state, s.engine, walks));
    s.frame();
    s.pin_at({0.25, -0.5});  // P: the pins file is written at once
    REQUIRE(s.space().pins.size() == 1);
    s.space().pins[0].name = "pin \xFF";  // a name that is not UTF-8 either
    s.frame();
    CHECK(s.state.messages.errors.empty());
    REQUIRE(fs::exists(pins));
  }
  Session s(pins);
  REQUIRE(editor_open_space(s.state, s.engine, walks));
  CHECK(s.state.messages.status == "opened " + walks + " (1 pin restored)");
  REQUIRE(s.space().pins.size() == 1);
  CHECK(s.space().pins[0] == PinnedPoint{"pin \xFF", {0.25, -0.5}, true});
}

TEST_CASE("pin store: bytes that are not UTF-8 are stored as hex and read back exactly") {
  PinStore store;
  pin_store_set(store, {"/data/caf\xE9.space", 12, 0x1234}, {{"\x82\xA0", {1, 2}, true}});
  const std::string json = pin_store_to_json(store);
  CHECK(json.find("\"hex\": \"2f646174612f636166e92e7370616365\"") != std::string::npos);
  auto back = pin_store_from_json(json, "pins.json");
  REQUIRE_MESSAGE(back.ok(), back.error());
  REQUIRE(back->spaces.size() == 1);
  CHECK(back->spaces[0].key.path == "/data/caf\xE9.space");
  CHECK(back->spaces[0].pins[0].name == "\x82\xA0");
}
