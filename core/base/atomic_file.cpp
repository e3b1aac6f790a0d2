#include "core/base/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace manimo {
namespace {

constexpr char kTempInfix[] = ".tmp-";
constexpr size_t kTempSuffixLength = 6;  // mkstemp's XXXXXX

// The folder of `path` as the file system sees it ("." for a bare name).
std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

bool is_temp_suffix(const std::string& s) {
  if (s.size() != kTempSuffixLength) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))) return false;
  return true;
}

// Removes TARGET.tmp-XXXXXX files beside `path` that no live writer holds locked: a writer
// keeps its lock until it renames or removes the file, and the lock dies with its process.
void remove_stale_temporaries(const std::string& path) {
  const std::string folder = folder_of(path);
  const std::string base = path.substr(path.find_last_of('/') + 1) + kTempInfix;
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name.compare(0, base.size(), base) != 0 || !is_temp_suffix(name.substr(base.size())))
      continue;
    const std::string stale = folder + "/" + name;
    const int fd = ::open(stale.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat st;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0)
      ::unlink(stale.c_str());
    ::close(fd);
  }
  ::closedir(dir);
}

// Creates and locks a fresh temporary file beside `path`; -1 with errno on failure.
int create_locked_temporary(const std::string& path, std::string& tmp) {
  for (int attempt = 0; attempt < 10; ++attempt) {
    tmp = path + kTempInfix + "XXXXXX";
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) return -1;
    // Another writer's clean-up may remove the file between mkstemp and flock: then the
    // path no longer names this file, and a new one is made.
    struct stat by_fd, by_path;
    if (::flock(fd, LOCK_EX) == 0 && ::fstat(fd, &by_fd) == 0 &&
        ::stat(tmp.c_str(), &by_path) == 0 && by_fd.st_ino == by_path.st_ino &&
        by_fd.st_dev == by_path.st_dev)
      return fd;
    ::close(fd);
  }
  errno = EAGAIN;
  return -1;
}

}  // namespace

Status write_file_atomically(const std::string& path, std::string_view contents) {
  remove_stale_temporaries(path);
  std::string tmp;
  const int fd = create_locked_temporary(path, tmp);
  if (fd < 0)
    return Error{path + ": cannot create a temporary file beside it: " + std::strerror(errno)};
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::unlink(tmp.c_str());
      ::close(fd);
      return Error{path + ": write failed: " + why};
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    ::close(fd);
    return Error{path + ": write failed: " + why};
  }
  // mkstemp creates 0600; give the file the permissions a plain open() would (0666 & ~umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  // Renamed while still locked, so no clean-up can take it for a killed run's file.
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    ::close(fd);
    return Error{path + ": cannot replace the file: " + why};
  }
  if (::close(fd) != 0) return Error{path + ": write failed: " + std::strerror(errno)};
  return ok_status();
}

Result<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open: " + std::strerror(errno)};
  // Reserved to the file's size and read in chunks: a stringstream copied a space file
  // three times (10 ms of a 2 MB file's `synth`).
  std::string out;
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size <= (std::uintmax_t{1} << 30)) out.reserve(static_cast<size_t>(size));
  }
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0)
    out.append(chunk, static_cast<size_t>(in.gcount()));
  if (in.bad()) return Error{path + ": read failed"};
  return out;
}

}  // namespace manimo
