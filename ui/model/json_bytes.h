// Byte strings (paths, names) in the editor's JSON files. JSON text must be UTF-8, but a
// path from an old archive may be Latin-1 or Shift-JIS; such a string is stored as
// {"hex": "..."} (its bytes), so it survives the round trip and keys pins exactly.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace manimo::ui {

// The string itself when it is UTF-8, else {"hex": its bytes in lower-case hex}.
nlohmann::json bytes_to_json(const std::string& bytes);
// Reads either form into `out`; false for anything else.
bool bytes_from_json(const nlohmann::json& j, std::string& out);

}  // namespace manimo::ui
