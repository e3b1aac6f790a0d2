// Turning command-line inputs into clips (core/bvh/clip_inputs.h): extensions, folders
// expanded in sorted order, the two input errors, reader warnings passed on and the first
// unreadable file as the error.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/bvh/clip_inputs.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;

namespace {
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
}  // namespace

TEST_CASE("a .bvh extension is recognised in any case, and only as the extension") {
  CHECK(has_bvh_extension("walk.bvh"));
  CHECK(has_bvh_extension("dir/WALK.BVH"));
  CHECK(has_bvh_extension("a.b.Bvh"));
  CHECK_FALSE(has_bvh_extension("walk.bvh.txt"));
  CHECK_FALSE(has_bvh_extension("bvh"));
  CHECK_FALSE(has_bvh_extension("walk.space"));
}

TEST_CASE("folders become their .bvh files in sorted order; files stay as given") {
  const std::string dir = temp_dir("clip_inputs_expand");
  const std::string chain = read_text(fixture("chain.bvh"));
  for (const char* name : {"b.bvh", "a.BVH", "c.bvh", "notes.txt"})
    write_text(dir + "/" + name, chain);
  std::filesystem::create_directory(dir + "/sub.bvh");  // a folder is not a file, even so named
  write_text(dir + "/sub.bvh/deep.bvh", chain);         // and folders are not searched

  auto r = expand_bvh_inputs({dir + "/c.bvh", dir});
  REQUIRE(r.ok());
  CHECK(*r ==
        std::vector<std::string>{dir + "/c.bvh", dir + "/a.BVH", dir + "/b.bvh", dir + "/c.bvh"});
  // A file is taken as given, whatever its extension (the reader reports what is wrong).
  auto txt = expand_bvh_inputs({dir + "/notes.txt"});
  REQUIRE(txt.ok());
  CHECK(*txt == std::vector<std::string>{dir + "/notes.txt"});
  CHECK(expand_bvh_inputs({})->empty());
}

TEST_CASE("a missing path and a folder without .bvh files are one-line errors naming them") {
  const std::string dir = temp_dir("clip_inputs_errors");
  auto missing = expand_bvh_inputs({dir + "/nope.bvh"});
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error() == dir + "/nope.bvh: no such file or folder");
  std::filesystem::create_directory(dir + "/empty");
  write_text(dir + "/empty/readme.txt", "no clips here");
  auto empty = expand_bvh_inputs({dir + "/empty"});
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.error() ==
        dir + "/empty: no clip files (.bvh, .fbx, .gltf, .glb, .dae) in this folder");
}

TEST_CASE("clips are named by their file stem and keep their path and motion") {
  const std::string dir = temp_dir("clip_inputs_read");
  const std::string chain = read_text(fixture("chain.bvh"));
  write_text(dir + "/walk_1.bvh", chain);
  write_text(dir + "/walk_2.bvh", chain);
  std::vector<std::string> warnings;
  auto r = read_source_clips({dir + "/walk_1.bvh", dir + "/walk_2.bvh"}, warnings);
  REQUIRE_MESSAGE(r.ok(), r.error());
  REQUIRE(r->size() == 2);
  CHECK((*r)[0].name == "walk_1");
  CHECK((*r)[0].file == dir + "/walk_1.bvh");
  CHECK((*r)[1].name == "walk_2");
  CHECK((*r)[0].motion.frame_count == 2);
  CHECK((*r)[0].motion.joint_count() == 4);
  CHECK((*r)[0].motion.skeleton().joints[1].name == "spine");
  CHECK(warnings.empty());
}

TEST_CASE("reader warnings are passed on; the first unreadable file is the error") {
  const std::string dir = temp_dir("clip_inputs_warn");
  std::string chain = read_text(fixture("chain.bvh"));
  const std::string good = chain;
  const size_t at = chain.find("Frames: 2");
  REQUIRE(at != std::string::npos);
  chain.replace(at, 9, "Frames: 3");  // promises a frame the file does not have
  write_text(dir + "/short.bvh", chain);
  write_text(dir + "/good.bvh", good);
  write_text(dir + "/bad.bvh", "HIERARCHY\nROOT\n");
  std::vector<std::string> warnings{"earlier"};
  auto r = read_source_clips({dir + "/good.bvh", dir + "/short.bvh"}, warnings);
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->size() == 2);
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0] == "earlier");  // appended, not replaced
  CHECK(warnings[1].rfind(dir + "/short.bvh:", 0) == 0);
  CHECK(warnings[1].find("Frames: says 3 but 2 frame lines follow") != std::string::npos);

  warnings.clear();
  auto bad = read_source_clips({dir + "/good.bvh", dir + "/bad.bvh", dir + "/nope.bvh"}, warnings);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().rfind(dir + "/bad.bvh:", 0) == 0);
}
