// Shared helpers for the tests: paths to fixtures and to the shared real data.
#pragma once
#include <string>
#include <vector>

namespace manimo::test {

// The repository root (for tests/fixtures and assets/).
std::string source_dir();
std::string fixture(const std::string& name);  // tests/fixtures/NAME

// ../shared/data/bandai, or "" when it is absent (a user's fresh clone has no ../shared).
// Tests that need it call this and skip, printing why, when it returns "".
std::string bandai_dir();
std::vector<std::string> bandai_files(const std::string& contains = "");

// Path of the built manimo executable, and a way to run it capturing stdout/stderr.
std::string manimo_exe();
struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
RunResult run_manimo(const std::string& args);

// A fresh, empty temporary directory for one test, removed when the test executable exits.
std::string temp_dir(const std::string& tag);

}  // namespace manimo::test

// Skips the rest of the current test case with a visible message when the data is absent.
#define MANIMO_REQUIRE_BANDAI(dir_var)                                                  \
  const std::string dir_var = manimo::test::bandai_dir();                               \
  if (dir_var.empty()) {                                                                \
    MESSAGE("SKIPPED: ../shared/data/bandai is absent; this test needs the real data"); \
    return;                                                                             \
  }
