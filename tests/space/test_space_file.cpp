// The space file: round trip, and clear one-line errors for damaged files.
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>

#include "core/base/atomic_file.h"
#include "core/space/space_file.h"
#include "space_test_data.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;

namespace {
std::uint64_t fnv(const std::string& s, size_t from) {
  std::uint64_t h = 1469598103934665603ull;
  for (size_t i = from; i < s.size(); ++i) {
    h ^= static_cast<unsigned char>(s[i]);
    h *= 1099511628211ull;
  }
  return h;
}
// Rewrites the header checksum so a payload edit gets past it and reaches validation.
std::string with_fixed_checksum(std::string bytes) {
  const std::uint64_t h = fnv(bytes, 32);
  std::memcpy(&bytes[24], &h, 8);
  return bytes;
}
}  // namespace

TEST_CASE("space file round trip keeps everything and rebuilds dense samples exactly") {
  const Space s = synthetic_space();
  REQUIRE(validate_space(s).ok());
  REQUIRE(s.recipes.size() == 54);
  const std::string dir = temp_dir("space-file");
  const std::string path = dir + "/walks.space";
  REQUIRE(save_space(path, s).ok());
  auto loaded = load_space(path);
  REQUIRE_MESSAGE(loaded.ok(), loaded.error());
  const Space& l = *loaded;
  CHECK(l.clips.size() == s.clips.size());
  for (size_t i = 0; i < s.clips.size(); ++i) {
    CHECK(l.clips[i].name == s.clips[i].name);
    CHECK(l.clips[i].file == s.clips[i].file);
    CHECK(l.clips[i].label == s.clips[i].label);
  }
  CHECK(l.parameters.samples == 60);
  CHECK(l.parameters.seed == 9);
  CHECK(l.coords == s.coords);
  CHECK(l.clip_coords == s.clip_coords);
  CHECK(l.resample_coords == s.resample_coords);
  CHECK(l.residual_variance == s.residual_variance);
  CHECK(l.clip_residual_variance == s.clip_residual_variance);
  CHECK(l.notes == s.notes);
  CHECK(l.neighbors_used == 5);
  CHECK(skeleton_difference(l.skeleton, s.skeleton) == "");
  CHECK(l.skeleton.joints[4].has_end_site);
  REQUIRE(l.samples.size() == s.samples.size());
  for (size_t i = 0; i < s.samples.size(); ++i) {
    CHECK(l.samples[i].rotations == s.samples[i].rotations);  // bit-identical replay
    CHECK(l.samples[i].translations == s.samples[i].translations);
  }
  CHECK(l.max_spacing == s.max_spacing);
  std::filesystem::remove_all(dir);
}

TEST_CASE("truncated space files give one clear line") {
  const std::string bytes = encode_space(synthetic_space());
  const size_t payload = bytes.size() - 32;
  for (size_t cut : {size_t(0), size_t(5), size_t(12), size_t(20), size_t(31), size_t(32),
                     size_t(100), bytes.size() / 2, bytes.size() - 1}) {
    auto r = decode_space(bytes.substr(0, cut), "f.space");
    REQUIRE_FALSE(r.ok());
    INFO("cut at " << cut << ": " << r.error());
    if (cut < 12)
      CHECK(r.error() == "f.space: not a Manimo space file (no MANIMO-SPACE header)");
    else if (cut < 32)
      CHECK(r.error() == "f.space: truncated space file (the header is incomplete)");
    else
      CHECK(r.error() == "f.space: truncated space file (" + std::to_string(cut - 32) + " of " +
                             std::to_string(payload) + " payload bytes)");
    CHECK(r.error().find('\n') == std::string::npos);
  }
}

TEST_CASE("bit flips anywhere are caught") {
  const std::string bytes = encode_space(synthetic_space());
  int caught = 0;
  for (size_t at = 0; at < bytes.size(); at += 97) {
    std::string bad = bytes;
    bad[at] ^= 0x10;
    auto r = decode_space(bad, "f.space");
    if (at >= 12 && at < 16) {
      REQUIRE_FALSE(r.ok());
      CHECK(r.error().find("f.space: space file version ") == 0);
    } else {
      REQUIRE_FALSE(r.ok());
      CHECK(r.error().find("f.space: ") == 0);
    }
    ++caught;
  }
  CHECK(caught > 10);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 1;
  CHECK(decode_space(flipped, "f.space").error() ==
        "f.space: corrupt space file (checksum mismatch; the file was damaged)");
  std::string longer = bytes + "xx";
  CHECK(decode_space(longer, "f.space").error() ==
        "f.space: corrupt space file (2 unexpected bytes after the payload)");
}

TEST_CASE("payload damage behind a valid checksum is still caught by validation") {
  const Space s = synthetic_space();
  const std::string bytes = encode_space(s);
  // Payload: dims (i32) at 32, neighbors (i32) at 36, epsilon (f64) at 40. A NaN there:
  std::string nan = bytes;
  const double q = std::nan("");
  std::memcpy(&nan[40], &q, 8);
  CHECK(decode_space(with_fixed_checksum(nan), "f.space").error() ==
        "f.space: corrupt space file (a non-finite number)");
  // Cut the payload short but keep header size/checksum consistent.
  // (16 bytes: the projection-terms count, the placed-sample count, the convention and the end
  // of the last note, whose length then exceeds the data.)
  std::string shorter = bytes.substr(0, bytes.size() - 16);
  const std::uint64_t size = shorter.size() - 32;
  std::memcpy(&shorter[16], &size, 8);
  CHECK(decode_space(with_fixed_checksum(shorter), "f.space").error() ==
        "f.space: corrupt space file (a count exceeds the data)");
  std::string dims = bytes;
  const std::int32_t minus = -3;
  std::memcpy(&dims[32], &minus, 4);
  CHECK(decode_space(with_fixed_checksum(dims), "f.space").error() ==
        "f.space: corrupt space file (bad build parameters)");
  // A recipe that points forward.
  Space fwd = s;
  fwd.recipes[0].sources[0] = 40;
  CHECK(decode_space(encode_space(fwd), "f.space").error() ==
        "f.space: corrupt space file (recipe of sample 6 refers to a later sample)");
  Space unnormal = s;
  unnormal.samples[2].rotations[3].coeffs() *= 2.0;
  CHECK(decode_space(encode_space(unnormal), "f.space").error() ==
        "f.space: corrupt space file (clip 2 has a non-unit rotation)");
  std::string version = bytes;
  version[12] = 9;
  CHECK(decode_space(version, "f.space").error() ==
        "f.space: space file version 9 is not supported (this build reads versions 1 to 5)");
}

TEST_CASE("loading a missing file or a non-space file") {
  auto missing = load_space("/nonexistent/x.space");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error() == "/nonexistent/x.space: cannot open: No such file or directory");
  CHECK(decode_space("HIERARCHY\nROOT Hips\n", "clip.bvh").error() ==
        "clip.bvh: not a Manimo space file (no MANIMO-SPACE header)");
}
