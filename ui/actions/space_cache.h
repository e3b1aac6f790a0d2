// Where the editor keeps spaces it built, so closing it loses nothing: every build from
// the library or the Clips tab is written (by the build worker, off the UI thread) to
// $XDG_CACHE_HOME/manimo/built/NAME-YYYYMMDD-HHMMSS.space, added to the recent list, and
// its pins persist under that file. The newest kKeptBuiltSpaces stay; older ones are
// deleted when a new one arrives.
#pragma once
#include <ctime>
#include <string>

namespace manimo::ui {

constexpr int kKeptBuiltSpaces = 10;

// $XDG_CACHE_HOME/manimo, else ~/.cache/manimo; "" when neither variable is set.
std::string manimo_cache_dir();
// The built-spaces directory: manimo_cache_dir()/built ("" without a cache dir).
std::string built_spaces_dir();
// DIR/NAME-YYYYMMDD-HHMMSS.space for a space named `space_name` built at `when` (local
// time); the name is reduced to a safe file stem. "" when `dir` is "".
std::string built_space_path(const std::string& dir, const std::string& space_name,
                             std::time_t when);
// Deletes all but the `keep` most recently written *.space files in `dir`; returns how many
// it deleted. A missing directory or a file that cannot be removed is skipped silently.
int prune_built_spaces(const std::string& dir, int keep);

}  // namespace manimo::ui
