// Whether an output path could be written now, checked before long work so a wrong -o
// fails at once instead of after a build.
#pragma once
#include <string>

#include "core/base/result.h"

namespace manimo {

// Its folder exists, is a folder and is writable, and `path` itself is not a folder.
// Errors read "PATH: cannot write it: the folder D does not exist" (or "D is not a folder",
// "it is a folder", "the folder D: Permission denied").
Status check_writable_target(const std::string& path);

}  // namespace manimo
