// Pinned points and where they persist between runs: settings_dir()/pins.json (so
// $XDG_CONFIG_HOME/manimo/pins.json, or ~/.config/manimo/pins.json), written atomically.
// Pins are stored per space file, recognised by its absolute path and by its size and
// content checksum: a file rebuilt or replaced at the same path is another space, and the
// pins made on the old one (whose coordinates would mean nothing there) are not applied.
// A missing file is simply no pins; a corrupt one is one error line, never a failure.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "ui/model/plot_view.h"

namespace manimo::ui {

// A synthesised point the user kept. `at`: where the plot showed it (1-D, 2-D: the point).
// `coords`: the full point for a space with d >= 3 (empty otherwise); pins.json keeps it
// as "coords" beside x and y.
struct PinnedPoint {
  std::string name;
  Vec2d at;
  bool selected = true;  // included in "export pinned"
  std::vector<double> coords{};
};
bool operator==(const PinnedPoint& a, const PinnedPoint& b);
inline bool operator!=(const PinnedPoint& a, const PinnedPoint& b) { return !(a == b); }

// Which space file, exactly. Empty `path` means none (a space built in this session).
struct SpaceFileKey {
  std::string path;  // absolute, symbolic links resolved
  std::uint64_t size_bytes = 0;
  std::uint64_t checksum = 0;  // FNV-1a 64 of the whole file
};
bool operator==(const SpaceFileKey& a, const SpaceFileKey& b);

// Reads the file to key it; an error names the file and the cause.
Result<SpaceFileKey> space_file_key(const std::string& path);

// The pins kept for one space file.
struct SpacePins {
  SpaceFileKey key;
  std::vector<PinnedPoint> pins;
};

// Everything pins.json holds: at most one entry per path.
struct PinStore {
  std::vector<SpacePins> spaces;
};

constexpr int kPinStoreVersion = 1;

std::string pins_path();  // settings_dir() + "/pins.json"; "" without a config directory

// A missing file is an empty store. Errors are one line naming the file, ending in
// "; saved pins ignored".
Result<PinStore> load_pin_store(const std::string& path);
Status save_pin_store(const std::string& path, const PinStore& store);
std::string pin_store_to_json(const PinStore& store);
Result<PinStore> pin_store_from_json(const std::string& text, const std::string& name);

// The pins stored for exactly this file (same path, size and checksum), nullptr if none.
const std::vector<PinnedPoint>* pin_store_find(const PinStore& store, const SpaceFileKey& key);
// Keeps `pins` for `key`, replacing any entry for the same path (pins of an earlier file
// there can never apply again). No pins removes the entry.
void pin_store_set(PinStore& store, const SpaceFileKey& key, std::vector<PinnedPoint> pins);

}  // namespace manimo::ui
