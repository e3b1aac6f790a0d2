// JSON lines on stdout. Names and paths are bytes and need not be UTF-8 (clips from
// Latin-1 or Shift-JIS archives, a path given by a script); JSON text must be, so bytes
// that are not UTF-8 are printed as U+FFFD and a note on stderr says which command did so.
#pragma once
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace manimo::app {

template <class Json>
std::string json_text(const Json& j, const char* command) {
  try {
    return j.dump();
  } catch (const nlohmann::json::type_error&) {  // 316: invalid UTF-8 in a string
    std::fprintf(stderr,
                 "%s: note: some names or paths are not UTF-8; their invalid bytes are shown "
                 "as U+FFFD in the JSON\n",
                 command);
    return j.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
}

template <class Json>
void print_json_line(const Json& j, const char* command) {
  std::printf("%s\n", json_text(j, command).c_str());
}

}  // namespace manimo::app
