#include "ui/model/json_bytes.h"

#include "core/base/utf8.h"

namespace manimo::ui {

nlohmann::json bytes_to_json(const std::string& bytes) {
  if (is_valid_utf8(bytes)) return bytes;
  return {{"hex", bytes_to_hex(bytes)}};
}

bool bytes_from_json(const nlohmann::json& j, std::string& out) {
  if (j.is_string()) {
    out = j.get<std::string>();
    return true;
  }
  if (!j.is_object() || j.size() != 1 || !j.contains("hex") || !j["hex"].is_string()) return false;
  return bytes_from_hex(j["hex"].get<std::string>(), out);
}

}  // namespace manimo::ui
