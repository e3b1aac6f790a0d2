#include "core/bvh/clip_file.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "core/bvh/bvh.h"
#include "core/bvh/gltf_write.h"
#include "core/bvh/scene_read.h"
#include "core/motion/motion_hierarchies.h"

namespace manimo {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

bool has_clip_extension(const std::string& path) { return *clip_format_name(path) != '\0'; }

const char* clip_format_name(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".bvh") return "BVH";
  if (ext == ".fbx") return "FBX";
  if (ext == ".gltf" || ext == ".glb") return "glTF";
  if (ext == ".dae") return "Collada";
  return "";
}

Result<ClipFile> read_clip_file(const std::string& path, const ConventionChoice& choice,
                                bool one_hierarchy) {
  const std::string ext = lower_extension(path);
  Result<BvhReadResult> read =
      ext == ".bvh" ? read_bvh(path)
      : has_scene_extension(path)
          ? read_scene_clip(path)
          : Result<BvhReadResult>(Error{path + ": unknown clip format '" + ext +
                                        "' (Manimo reads .bvh, .fbx, .gltf, .glb and .dae)"});
  if (!read) return Error{read.error()};
  ClipFile out;
  out.warnings = std::move(read->warnings);
  out.motion = std::move(read->motion);

  const std::vector<int> roots = hierarchy_roots(out.motion.skeleton());
  out.hierarchies = static_cast<int>(roots.size());
  const int animated = most_animated_hierarchy(out.motion);
  if (roots.size() > 1) {
    std::string others;
    for (int r : roots)
      if (r != animated)
        others += (others.empty() ? "'" : ", '") + out.motion.skeleton().joints[r].name + "'";
    if (one_hierarchy) {
      out.notes.push_back(path + ": " + std::to_string(roots.size()) + " hierarchies; using '" +
                          out.motion.skeleton().joints[animated].name +
                          "' (the animated one), ignoring " + others);
      out.motion = extract_hierarchy(out.motion, animated);
    } else {
      out.notes.push_back(path + ": " + std::to_string(roots.size()) + " hierarchies, all kept");
    }
  }

  // The convention is judged on the animated hierarchy (a prop says nothing about units).
  out.guess = detect_convention(
      roots.size() > 1 && !one_hierarchy ? extract_hierarchy(out.motion, animated) : out.motion);
  out.source = out.guess.convention;
  if (choice.up) out.source.up = *choice.up;
  if (choice.unit) out.source.unit = *choice.unit;
  const bool chosen = choice.up || choice.unit;
  std::string how;
  if (chosen) {
    how = "as given";
  } else {
    how = "detected: body " + number(out.guess.height) + " " + unit_name(out.source.unit) + " tall";
  }
  // A clip already in the internal convention needs no word; one that fits no unit keeps
  // it too (a chain, a prop, a tiny test rig).
  if (out.source != ClipConvention{})
    out.notes.push_back(path + ": " + convention_name(out.source) + " (" + how +
                        "); converted to " + convention_name(ClipConvention{}));
  convert_to_internal(out.motion, out.source);
  return out;
}

Status write_clip_file(const std::string& path, const Motion& motion,
                       const ClipConvention& target) {
  const std::string ext = lower_extension(path);
  if (ext == ".glb" || ext == ".gltf") return write_gltf(path, motion);
  if (ext != ".bvh")
    return Error{path + ": cannot write '" + ext + "' files (Manimo writes .bvh, .glb and .gltf)"};
  if (target == ClipConvention{}) return write_bvh(path, motion);
  Motion out = motion;
  convert_from_internal(out, target);
  return write_bvh(path, out);
}

}  // namespace manimo
