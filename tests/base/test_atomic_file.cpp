// write_file_atomically leaves nothing behind: no temporary file after a failed write,
// and the temporary files of a killed run are removed by the next write to that target.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/base/atomic_file.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;
namespace fs = std::filesystem;

namespace {
std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}
void touch(const std::string& path) { std::ofstream(path) << "partial"; }
}  // namespace

TEST_CASE("a write that cannot replace its target removes its temporary file") {
  const std::string dir = temp_dir("atomic-fail");
  fs::create_directory(dir + "/target");  // rename() of a file over a folder fails
  const Status s = write_file_atomically(dir + "/target", "data");
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().find(dir + "/target: cannot replace the file") == 0);
  CHECK(names_in(dir) == std::vector<std::string>{"target"});
}

TEST_CASE("temporary files of a killed run are removed by the next write") {
  const std::string dir = temp_dir("atomic-stale");
  touch(dir + "/a.space.tmp-AbC123");  // as mkstemp names them
  touch(dir + "/a.space.tmp-zz9XyQ");
  touch(dir + "/b.space.tmp-AbC123");  // another target's: not ours to remove
  touch(dir + "/a.space.tmp-short");   // not the temporary-file pattern
  touch(dir + "/a.space.tmp-AbC1234");
  REQUIRE(write_file_atomically(dir + "/a.space", "new").ok());
  CHECK(names_in(dir) == std::vector<std::string>{"a.space", "a.space.tmp-AbC1234",
                                                  "a.space.tmp-short", "b.space.tmp-AbC123"});
  CHECK(*read_file(dir + "/a.space") == "new");
}

TEST_CASE("a temporary file another writer still holds is left alone") {
  const std::string dir = temp_dir("atomic-busy");
  const std::string busy = dir + "/a.space.tmp-Busy01";
  touch(busy);
  // A live writer holds a lock on its temporary file for as long as it writes.
  const int fd = ::open(busy.c_str(), O_RDWR);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  REQUIRE(write_file_atomically(dir + "/a.space", "new").ok());
  CHECK(fs::exists(busy));
  ::close(fd);
  REQUIRE(write_file_atomically(dir + "/a.space", "newer").ok());
  CHECK_FALSE(fs::exists(busy));
}
