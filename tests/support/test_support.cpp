#include "test_support.h"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace manimo::test {

std::string source_dir() { return MANIMO_SOURCE_DIR; }
std::string fixture(const std::string& name) { return source_dir() + "/tests/fixtures/" + name; }

std::string bandai_dir() {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(MANIMO_BANDAI_DIR, ec);
  if (ec || !fs::is_directory(p)) return "";
  return p.string();
}

std::vector<std::string> bandai_files(const std::string& contains) {
  std::vector<std::string> files;
  const std::string dir = bandai_dir();
  if (dir.empty()) return files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".bvh" && name.find(contains) != std::string::npos)
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string manimo_exe() { return MANIMO_EXE; }

static std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunResult run_manimo(const std::string& args) {
  const std::string dir = temp_dir("run");
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const std::string cmd =
      "'" + manimo_exe() + "' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
  RunResult r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove_all(dir);
  return r;
}

namespace {
// Every temporary directory a test asked for is removed when the test executable exits,
// so neither passing nor failing runs leave files behind in /tmp.
struct TempDirRegistry {
  std::vector<fs::path> dirs;
  ~TempDirRegistry() {
    std::error_code ec;
    for (const fs::path& d : dirs) fs::remove_all(d, ec);
  }
};
TempDirRegistry& temp_dir_registry() {
  static TempDirRegistry registry;
  return registry;
}
}  // namespace

std::string temp_dir(const std::string& tag) {
  static std::mt19937_64 rng(std::random_device{}());
  fs::path p = fs::temp_directory_path() / ("manimo-test-" + tag + "-" + std::to_string(rng()));
  fs::create_directories(p);
  temp_dir_registry().dirs.push_back(p);
  return p.string();
}

}  // namespace manimo::test
