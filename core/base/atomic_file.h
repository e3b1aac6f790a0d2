// Writes a whole file or nothing: data goes to a temporary file beside the target, is
// flushed, then renamed over it, so a crash or a full disk never leaves a half-written file.
#pragma once
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace manimo {

Status write_file_atomically(const std::string& path, std::string_view contents);
Result<std::string> read_file(const std::string& path);

}  // namespace manimo
