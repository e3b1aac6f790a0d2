// Persisting pins per space file: restored when a space file is opened, written (whole
// pins.json, atomically) whenever the pins of a file-backed space change.
#include <string>

#include "ui/actions/editor_actions.h"

namespace manimo::ui {

int editor_attach_pins(EditorState& state, LoadedSpace& space, const std::string& path,
                       bool restore) {
  if (state.pins_path.empty()) return 0;
  space.pins_key = {};
  Result<SpaceFileKey> key = space_file_key(path);
  if (!key) {
    editor_error(state, key.error() + "; its pins will not be kept");
    return 0;
  }
  space.pins_key = *key;
  space.pins_file = space.view.file;
  space.pins_unsaved = !restore;  // a file just written: its pins go under the new key
  space.saved_pins = space.pins;
  if (!restore) return 0;
  Result<PinStore> store = load_pin_store(state.pins_path);
  if (!store) {
    // The corrupt file is replaced by the next pin change; until then nothing is restored.
    editor_error(state, store.error());
    return 0;
  }
  const std::vector<PinnedPoint>* pins = pin_store_find(*store, *key);
  if (!pins) return 0;
  space.pins = *pins;
  space.saved_pins = *pins;
  return static_cast<int>(pins->size());
}

void editor_save_pins(EditorState& state) {
  if (state.pins_path.empty()) return;
  for (LoadedSpace& space : state.spaces) {
    if (space.pins_key.path.empty() || space.view.file != space.pins_file) continue;
    if (!space.pins_unsaved && space.pins == space.saved_pins) continue;
    // Marked saved even if the write fails: one message per change, not one per frame.
    space.saved_pins = space.pins;
    space.pins_unsaved = false;
    // Re-read, so pins another editor wrote for other spaces meanwhile are kept.
    Result<PinStore> on_disk = load_pin_store(state.pins_path);
    PinStore store = on_disk ? std::move(on_disk.value()) : PinStore{};
    pin_store_set(store, space.pins_key, space.pins);
    if (Status written = save_pin_store(state.pins_path, store); !written)
      editor_error(state, written.error() + "; pins are not saved");
  }
}

}  // namespace manimo::ui
