// Where the editor keeps the spaces it built (ui/actions/space_cache.h): the cache folder
// from XDG_CACHE_HOME or HOME, file names from the space name and the build time, and
// pruning to the newest files.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "test_support.h"
#include "ui/actions/space_cache.h"

using namespace manimo;
using namespace manimo::ui;
namespace fs = std::filesystem;

namespace {
// Sets an environment variable for one scope and restores the old value after it.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(const char* n, const char* value) : name(n) {
    if (const char* v = std::getenv(n)) old = v;
    if (value)
      setenv(n, value, 1);
    else
      unsetenv(n);
  }
  ~ScopedEnv() {
    if (old)
      setenv(name.c_str(), old->c_str(), 1);
    else
      unsetenv(name.c_str());
  }
};

void touch(const fs::path& p, fs::file_time_type when) {
  std::ofstream(p) << "x";
  fs::last_write_time(p, when);
}
}  // namespace

TEST_CASE("the cache folder follows XDG_CACHE_HOME, then HOME, else there is none") {
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "/tmp/xdg");
    ScopedEnv home("HOME", "/home/someone");
    CHECK(manimo_cache_dir() == "/tmp/xdg/manimo");
    CHECK(built_spaces_dir() == "/tmp/xdg/manimo/built");
  }
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "");  // empty counts as unset
    ScopedEnv home("HOME", "/home/someone");
    CHECK(manimo_cache_dir() == "/home/someone/.cache/manimo");
    CHECK(built_spaces_dir() == "/home/someone/.cache/manimo/built");
  }
  {
    ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
    ScopedEnv home("HOME", nullptr);
    CHECK(manimo_cache_dir() == "");
    CHECK(built_spaces_dir() == "");
  }
}

TEST_CASE("a built space's file is NAME-YYYYMMDD-HHMMSS.space in local time, the name made safe") {
  ScopedEnv tz("TZ", "UTC");
  tzset();
  // 2026-12-16 18:05:09 UTC.
  const std::time_t when = 1797444309;
  CHECK(built_space_path("/c/built", "walks", when) == "/c/built/walks-20261216-180509.space");
  CHECK(built_space_path("/c/built", "my walks/2", when) ==
        "/c/built/my_walks_2-20261216-180509.space");
  CHECK(built_space_path("/c/built", "..hidden", when) == "/c/built/hidden-20261216-180509.space");
  CHECK(built_space_path("", "walks", when) == "");
}

TEST_CASE("pruning keeps the newest .space files and leaves everything else") {
  const std::string dir = test::temp_dir("space_cache_prune");
  const auto now = fs::file_time_type::clock::now();
  for (int i = 0; i < 5; ++i)
    touch(fs::path(dir) / ("s" + std::to_string(i) + ".space"), now - std::chrono::hours(5 - i));
  touch(fs::path(dir) / "old.txt", now - std::chrono::hours(100));
  CHECK(prune_built_spaces(dir, 2) == 3);
  CHECK(fs::exists(fs::path(dir) / "s4.space"));  // newest
  CHECK(fs::exists(fs::path(dir) / "s3.space"));
  CHECK_FALSE(fs::exists(fs::path(dir) / "s2.space"));
  CHECK_FALSE(fs::exists(fs::path(dir) / "s0.space"));
  CHECK(fs::exists(fs::path(dir) / "old.txt"));  // not a space
  CHECK(prune_built_spaces(dir, 2) == 0);        // already within the limit
  CHECK(prune_built_spaces(dir, -1) == 2);       // a negative count keeps none
  CHECK(prune_built_spaces(dir + "/missing", 1) == 0);
}
