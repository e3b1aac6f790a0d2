#include "ui/model/pin_store.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/base/fnv1a.h"
#include "ui/model/json_bytes.h"
#include "ui/model/settings.h"

namespace manimo::ui {

namespace fs = std::filesystem;

namespace {
std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

bool parse_hex16(const std::string& s, std::uint64_t& out) {
  if (s.size() != 16) return false;
  out = 0;
  for (char c : s) {
    int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (d < 0) return false;
    out = out << 4 | std::uint64_t(d);
  }
  return true;
}

// Thrown inside pin_store_from_json only, for a field of the wrong shape.
struct Malformed {
  std::string what;
};

const nlohmann::json& field(const nlohmann::json& obj, const char* name, const std::string& where) {
  auto it = obj.find(name);
  if (it == obj.end()) throw Malformed{where + ": '" + name + "' is missing"};
  return *it;
}
}  // namespace

bool operator==(const PinnedPoint& a, const PinnedPoint& b) {
  return a.name == b.name && a.at.x == b.at.x && a.at.y == b.at.y && a.selected == b.selected &&
         a.coords == b.coords;
}

bool operator==(const SpaceFileKey& a, const SpaceFileKey& b) {
  return a.path == b.path && a.size_bytes == b.size_bytes && a.checksum == b.checksum;
}

Result<SpaceFileKey> space_file_key(const std::string& path) {
  Result<std::string> bytes = read_file(path);
  if (!bytes) return Error{bytes.error()};
  std::error_code ec;
  fs::path absolute = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) absolute = fs::absolute(path, ec).lexically_normal();
  return SpaceFileKey{absolute.string(), bytes->size(), fnv1a64(*bytes)};
}

std::string pins_path() {
  const std::string dir = settings_dir();
  return dir.empty() ? "" : dir + "/pins.json";
}

std::string pin_store_to_json(const PinStore& store) {
  nlohmann::json spaces = nlohmann::json::array();
  for (const SpacePins& s : store.spaces) {
    nlohmann::json pins = nlohmann::json::array();
    for (const PinnedPoint& p : s.pins) {
      const bool finite =
          std::isfinite(p.at.x) && std::isfinite(p.at.y) &&
          std::all_of(p.coords.begin(), p.coords.end(), [](double c) { return std::isfinite(c); });
      if (!finite) continue;  // JSON has no NaN
      nlohmann::json pin = {
          {"name", bytes_to_json(p.name)}, {"x", p.at.x}, {"y", p.at.y}, {"selected", p.selected}};
      if (!p.coords.empty()) pin["coords"] = p.coords;
      pins.push_back(std::move(pin));
    }
    spaces.push_back({{"path", bytes_to_json(s.key.path)},
                      {"size_bytes", s.key.size_bytes},
                      {"fnv1a64", hex16(s.key.checksum)},
                      {"pins", pins}});
  }
  nlohmann::json j;
  j["version"] = kPinStoreVersion;
  j["spaces"] = spaces;
  return j.dump(2) + "\n";
}

Result<PinStore> pin_store_from_json(const std::string& text, const std::string& name) {
  const std::string ignored = "; saved pins ignored";
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return Error{name + ": not a JSON object" + ignored};
  PinStore store;
  try {
    const nlohmann::json& version = field(j, "version", "the file");
    if (!version.is_number_integer() || version.get<long long>() != kPinStoreVersion)
      throw Malformed{"version " + version.dump() + " is not supported (this editor reads " +
                      std::to_string(kPinStoreVersion) + ")"};
    const nlohmann::json& spaces = field(j, "spaces", "the file");
    if (!spaces.is_array()) throw Malformed{"'spaces' is not an array"};
    for (size_t i = 0; i < spaces.size(); ++i) {
      const std::string where = "spaces[" + std::to_string(i) + "]";
      const nlohmann::json& s = spaces[i];
      if (!s.is_object()) throw Malformed{where + " is not an object"};
      SpacePins entry;
      const nlohmann::json& path = field(s, "path", where);
      const nlohmann::json& size = field(s, "size_bytes", where);
      const nlohmann::json& sum = field(s, "fnv1a64", where);
      const nlohmann::json& pins = field(s, "pins", where);
      if (!bytes_from_json(path, entry.key.path))
        throw Malformed{where + ": 'path' is not a string"};
      if (!size.is_number_unsigned()) throw Malformed{where + ": 'size_bytes' is not a byte count"};
      if (!sum.is_string() || !parse_hex16(sum.get<std::string>(), entry.key.checksum))
        throw Malformed{where + ": 'fnv1a64' is not 16 lower-case hex digits"};
      if (!pins.is_array()) throw Malformed{where + ": 'pins' is not an array"};
      entry.key.size_bytes = size.get<std::uint64_t>();
      for (size_t k = 0; k < pins.size(); ++k) {
        const std::string at = where + ".pins[" + std::to_string(k) + "]";
        const nlohmann::json& p = pins[k];
        if (!p.is_object()) throw Malformed{at + " is not an object"};
        const nlohmann::json& pin_name = field(p, "name", at);
        const nlohmann::json& x = field(p, "x", at);
        const nlohmann::json& y = field(p, "y", at);
        std::string name_bytes;
        if (!bytes_from_json(pin_name, name_bytes))
          throw Malformed{at + ": 'name' is not a string"};
        if (!x.is_number() || !y.is_number()) throw Malformed{at + ": 'x' and 'y' must be numbers"};
        PinnedPoint pin{name_bytes, {x.get<double>(), y.get<double>()}, true};
        if (auto sel = p.find("selected"); sel != p.end()) {
          if (!sel->is_boolean()) throw Malformed{at + ": 'selected' is not true or false"};
          pin.selected = sel->get<bool>();
        }
        if (auto coords = p.find("coords"); coords != p.end()) {
          if (!coords->is_array() || coords->empty() ||
              !std::all_of(coords->begin(), coords->end(),
                           [](const nlohmann::json& c) { return c.is_number(); }))
            throw Malformed{at + ": 'coords' is not an array of numbers"};
          for (const nlohmann::json& c : *coords) pin.coords.push_back(c.get<double>());
        }
        entry.pins.push_back(std::move(pin));
      }
      store.spaces.push_back(std::move(entry));
    }
  } catch (const Malformed& m) {
    return Error{name + ": " + m.what + ignored};
  } catch (const nlohmann::json::exception& e) {  // not expected after the checks above
    return Error{name + ": " + e.what() + ignored};
  }
  return store;
}

Result<PinStore> load_pin_store(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec) && !ec) return PinStore{};
  Result<std::string> text = read_file(path);
  if (!text) return Error{text.error() + "; saved pins ignored"};
  return pin_store_from_json(*text, path);
}

Status save_pin_store(const std::string& path, const PinStore& store) {
  std::error_code ec;
  if (const fs::path dir = fs::path(path).parent_path(); !dir.empty())
    fs::create_directories(dir, ec);
  if (ec) return Error{path + ": cannot create its directory: " + ec.message()};
  return write_file_atomically(path, pin_store_to_json(store));
}

const std::vector<PinnedPoint>* pin_store_find(const PinStore& store, const SpaceFileKey& key) {
  for (const SpacePins& s : store.spaces)
    if (s.key == key) return &s.pins;
  return nullptr;
}

void pin_store_set(PinStore& store, const SpaceFileKey& key, std::vector<PinnedPoint> pins) {
  auto& v = store.spaces;
  v.erase(std::remove_if(v.begin(), v.end(),
                         [&](const SpacePins& s) { return s.key.path == key.path; }),
          v.end());
  if (!pins.empty()) v.push_back({key, std::move(pins)});
}

}  // namespace manimo::ui
