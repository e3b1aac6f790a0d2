// The space file reader's limits: counts and sizes checked without overflow before
// anything is allocated, decompression bombs refused with their numbers, absurd values
// refused, names that are not UTF-8 kept as bytes.
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/base/atomic_file.h"
#include "core/base/number_text.h"
#include "core/space/space_file.h"
#include "core/space/space_limits.h"
#include "space_test_data.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;

namespace {

// Offset of the first occurrence of `v`'s bytes in `bytes` (the test plants unique values).
size_t find_double(const std::string& bytes, double v) {
  char b[8];
  std::memcpy(b, &v, 8);
  const size_t at = bytes.find(std::string(b, 8));
  REQUIRE(at != std::string::npos);
  return at;
}

void put_u32(std::string& bytes, size_t at, std::uint32_t v) { std::memcpy(&bytes[at], &v, 4); }

// The payload edited behind a header whose size and checksum match it again.
std::string refreshed(const std::string& bytes) {
  return space_file_with_payload(bytes.substr(kSpaceFileHeaderBytes));
}

}  // namespace

TEST_CASE("a matrix whose rows x cols x 8 wraps around 2^64 is refused, not allocated") {
  Space s = synthetic_space();
  s.coords(0, 0) = 12345.678;  // marks where the final coordinates start
  std::string bytes = encode_space(s);
  const size_t data = find_double(bytes, 12345.678);
  put_u32(bytes, data - 8, 1u << 31);  // rows
  put_u32(bytes, data - 4, 1u << 30);  // cols: 2^31 * 2^30 * 8 = 2^64 = 0 (mod 2^64)
  CHECK(decode_space(refreshed(bytes), "m.space").error() ==
        "m.space: corrupt space file (a matrix of 2147483648 x 1073741824 exceeds the data)");
}

TEST_CASE("counts whose element sizes overflow are refused") {
  Space s = synthetic_space();
  s.residual_variance = {777.25};
  std::string bytes = encode_space(s);
  const size_t data = find_double(bytes, 777.25);
  put_u32(bytes, data - 4, 0xFFFFFFFFu);
  CHECK(decode_space(refreshed(bytes), "c.space").error() ==
        "c.space: corrupt space file (a count exceeds the data)");
}

TEST_CASE("a decompression bomb (few bytes of recipes, gigabytes of motion) is refused") {
  // One long clip and many one-source copy recipes: each recipe is 16 bytes in the file
  // and a whole clip's motion in memory.
  Space s = synthetic_space(2, 2);
  s.frames = 10000;
  s.parameters.samples = 0;
  for (Motion& m : s.samples) m = chain_motion(10000, 0.1, 1.0, 0.2, 0.0);
  const int copies = 300;
  s.recipes.assign(copies, SampleRecipe{{0}, {1.0}});
  s.coords = Eigen::MatrixXd::Random(2 + copies, 2);
  s.resample_coords = s.coords;
  const std::string bytes = encode_space(s);
  CHECK(bytes.size() < 6'000'000);
  const int joints = s.skeleton.joint_count();
  const double mib = (2.0 + copies) * 10000 * joints * 56 / (1 << 20);
  char expect[200];
  std::snprintf(expect, sizeof expect,
                "b.space: corrupt space file (302 samples x 10000 frames x %d joints of motion "
                "take %.0f MiB; a space holds at most %d MiB)",
                joints, mib, static_cast<int>(kMaxSpaceMotionBytes >> 20));
  CHECK(decode_space(bytes, "b.space").error() == expect);
}

TEST_CASE("too many dense samples or recipe sources are refused before decoding") {
  Space s = synthetic_space(2, 2);
  s.recipes.assign(kMaxSpaceSamples, SampleRecipe{{0}, {1.0}});
  s.coords = Eigen::MatrixXd::Zero(2 + kMaxSpaceSamples, 2);
  CHECK(decode_space(encode_space(s), "r.space").error() ==
        "r.space: corrupt space file (" + std::to_string(kMaxSpaceSamples + 2) +
            " samples; a space holds at most " + std::to_string(kMaxSpaceSamples) + ")");
  Space t = synthetic_space(2, 2);
  t.recipes = {SampleRecipe{std::vector<int>(40, 0), std::vector<double>(40, 1.0 / 40)}};
  t.coords = Eigen::MatrixXd::Zero(3, 2);
  CHECK(decode_space(encode_space(t), "k.space").error() ==
        "k.space: corrupt space file (a recipe blends 40 samples; at most 16)");
}

TEST_CASE("a frame time outside 1e-5 to 10 s is refused") {
  for (double dt : {1e308, 11.0, 1e-9}) {
    Space s = synthetic_space();
    s.frame_time_s = dt;
    for (Motion& m : s.samples) m.frame_time_s = dt;
    CHECK(decode_space(encode_space(s), "t.space").error() ==
          "t.space: corrupt space file (frame time " + number_text(dt) +
              " s is out of range (1e-05 to 10 seconds))");
  }
}

TEST_CASE("a neighbour count the space cannot have is refused with the file's name") {
  for (int k : {-1, 0, 60, 100000}) {
    Space s = synthetic_space();  // 60 samples
    s.neighbors_used = k;
    CHECK(decode_space(encode_space(s), "n.space").error() ==
          "n.space: corrupt space file (neighbors_used " + std::to_string(k) +
              " is not between 1 and 59)");
  }
}

TEST_CASE("names that are not UTF-8 are kept byte for byte") {
  Space s = synthetic_space();
  s.clips[0].name = "caf\xE9";
  s.skeleton.joints[1].name = "\x82\xA0";  // Shift-JIS
  {
    const SharedSkeleton shared = share_skeleton(s.skeleton);
    for (Motion& m : s.samples) m.set_skeleton(shared);
  }
  s.notes = {"\xFF"};
  auto back = decode_space(encode_space(s), "u.space");
  REQUIRE_MESSAGE(back.ok(), back.error());
  CHECK(back->clips[0].name == "caf\xE9");
  CHECK(back->skeleton.joints[1].name == "\x82\xA0");
  CHECK(back->notes == std::vector<std::string>{"\xFF"});
}

TEST_CASE("a file larger than any space is refused before it is read") {
  const std::string path = temp_dir("space-huge") + "/huge.space";
  {
    std::ofstream f(path, std::ios::binary);
    f << "MANIMO-SPACE";
  }
  std::filesystem::resize_file(path, kMaxSpaceFileBytes + 1);
  CHECK(load_space(path).error() == path + ": " + std::to_string(kMaxSpaceFileBytes + 1) +
                                        " bytes is larger than any space file (at most " +
                                        std::to_string(kMaxSpaceFileBytes) + ")");
}

TEST_CASE("a matrix with an empty dimension cannot make the reader loop for billions of rows") {
  Space s = synthetic_space();
  s.coords(0, 0) = 12345.678;
  std::string bytes = encode_space(s);
  const size_t data = find_double(bytes, 12345.678);
  put_u32(bytes, data - 8, 0xFFFFFFFFu);  // rows
  put_u32(bytes, data - 4, 0);            // cols: no data needed at all
  CHECK(decode_space(refreshed(bytes), "e.space").error() ==
        "e.space: corrupt space file (a matrix of 4294967295 x 0 is larger than any space's)");
}

TEST_CASE("a name with a newline in a corrupt file still gives a one-line error") {
  Space s = synthetic_space();
  s.skeleton.joints[2].name = "knee\nsecond line";
  s.skeleton.joints[2].parent = 7;  // a bad parent index, reported with the joint's name
  {
    const SharedSkeleton shared = share_skeleton(s.skeleton);
    for (Motion& m : s.samples) m.set_skeleton(shared);
  }
  CHECK(decode_space(encode_space(s), "j.space").error() ==
        "j.space: corrupt space file (joint 'knee?second line' has a bad parent index)");
}
