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
  std::vector<std::string> errors;  // every unreadable file, so one run names them all
  for (const std::string& f : files) {
    auto r = read_clip_file(f, choice, true);
    if (!r) {
      errors.push_back(r.error());
      continue;
    }
    warnings.insert(warnings.end(), r->warnings.begin(), r->warnings.end());
    notes.insert(notes.end(), r->notes.begin(), r->notes.end());
    SourceClip clip{fs::path(f).stem().string(), f, std::move(r->motion)};
    clip.convention = r->source;
    clips.push_back(std::move(clip));
  }
  if (errors.size() == 1) return Error{errors[0]};
  if (!errors.empty()) {
    std::string all;
    for (const std::string& e : errors) all += e + "\n";
    return Error{all + std::to_string(errors.size()) + " of " + std::to_string(files.size()) +
                 " input files cannot be read (listed above)"};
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
