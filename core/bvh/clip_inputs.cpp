#include "core/bvh/clip_inputs.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/bvh/bvh.h"

namespace manimo {

namespace fs = std::filesystem;

bool has_bvh_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".bvh";
}

Result<std::vector<std::string>> expand_bvh_inputs(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(in, ec))
        if (e.is_regular_file() && has_bvh_extension(e.path().string()))
          found.push_back(e.path().string());
      if (found.empty()) return Error{in + ": no .bvh files in this folder"};
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(in, ec)) {
      files.push_back(in);
    } else {
      return Error{in + ": no such file or folder"};
    }
  }
  return files;
}

Result<std::vector<SourceClip>> read_source_clips(const std::vector<std::string>& files,
                                                  std::vector<std::string>& warnings) {
  std::vector<SourceClip> clips;
  clips.reserve(files.size());
  for (const std::string& f : files) {
    auto r = read_bvh(f);
    if (!r) return Error{r.error()};
    warnings.insert(warnings.end(), r->warnings.begin(), r->warnings.end());
    clips.push_back({fs::path(f).stem().string(), f, std::move(r->motion)});
  }
  return clips;
}

}  // namespace manimo
