#include "core/base/output_path.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace manimo {
namespace {

// The folder of `path` as the file system sees it ("." for a bare name).
std::string folder_of_path(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

Status check_writable_target(const std::string& path) {
  const std::string cannot = path + ": cannot write it: ";
  if (path.empty()) return Error{"an output path is empty"};
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return Error{cannot + "it is a folder"};
  const std::string folder = folder_of_path(path);
  if (::stat(folder.c_str(), &st) != 0) {
    if (errno == ENOENT) return Error{cannot + "the folder " + folder + " does not exist"};
    if (errno == ENOTDIR) return Error{cannot + "a part of " + folder + " is not a folder"};
    return Error{cannot + folder + ": " + std::strerror(errno)};
  }
  if (!S_ISDIR(st.st_mode)) return Error{cannot + folder + " is not a folder"};
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    return Error{cannot + "the folder " + folder + ": " + std::strerror(errno)};
  return ok_status();
}

}  // namespace manimo
