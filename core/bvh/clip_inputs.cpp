#include "core/bvh/clip_inputs.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/bvh/bvh.h"
#include "core/bvh/clip_file.h"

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
        if (e.is_regular_file() && has_clip_extension(e.path().string()))
          found.push_back(e.path().string());
      if (found.empty())
        return Error{in + ": no clip files (.bvh, .fbx, .gltf, .glb, .dae) in this folder"};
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
                                                  std::vector<std::string>& warnings,
                                                  std::vector<std::string>& notes,
                                                  const ConventionChoice& choice) {
  std::vector<SourceClip> clips;
  clips.reserve(files.size());
  for (const std::string& f : files) {
    auto r = read_clip_file(f, choice, true);
    if (!r) return Error{r.error()};
    warnings.insert(warnings.end(), r->warnings.begin(), r->warnings.end());
    notes.insert(notes.end(), r->notes.begin(), r->notes.end());
    SourceClip clip{fs::path(f).stem().string(), f, std::move(r->motion)};
    clip.convention = r->source;
    clips.push_back(std::move(clip));
  }
  return clips;
}

Result<std::vector<SourceClip>> read_source_clips(const std::vector<std::string>& files,
                                                  std::vector<std::string>& warnings) {
  std::vector<std::string> notes;
  auto clips = read_source_clips(files, warnings, notes);
  warnings.insert(warnings.end(), notes.begin(), notes.end());
  return clips;
}

}  // namespace manimo
