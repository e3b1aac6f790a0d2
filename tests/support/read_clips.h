// Test helpers: BVH files read as SourceClips through core/bvh/clip_inputs.h (named by file
// stem, as the command line reads them), and the committed demo clips of one group
// (assets/demo/GROUP/*.bvh, sorted).
#pragma once
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/bvh/clip_inputs.h"
#include "test_support.h"

namespace manimo::test {

inline std::vector<SourceClip> read_clips(const std::vector<std::string>& files) {
  std::vector<std::string> warnings;
  auto clips = read_source_clips(files, warnings);
  REQUIRE_MESSAGE(clips.ok(), clips.error());
  return std::move(*clips);
}

inline std::vector<std::string> demo_clip_files(const std::string& group) {
  auto files = expand_bvh_inputs({source_dir() + "/assets/demo/" + group});
  REQUIRE_MESSAGE(files.ok(), files.error());
  return std::move(*files);
}

inline std::vector<SourceClip> read_demo_clips(const std::string& group) {
  return read_clips(demo_clip_files(group));
}

}  // namespace manimo::test
