// The BVH reader and writer on the 92 real Bandai clips (skipped when the data is absent).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/motion/kinematics.h"
#include "test_support.h"

using namespace manimo;

namespace {
double max_position_difference(const Motion& a, const Motion& b) {
  const auto pa = joint_positions_all_frames(a);
  const auto pb = joint_positions_all_frames(b);
  REQUIRE(pa.size() == pb.size());
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  return worst;
}

// The frame lines' numbers of a BVH text (everything after the "Frame Time:" line).
std::vector<std::vector<double>> frame_values(const std::string& text) {
  std::vector<std::vector<double>> rows;
  size_t pos = text.find('\n', text.find("Frame Time:"));
  while (pos != std::string::npos && pos + 1 < text.size()) {
    const size_t end = text.find('\n', pos + 1);
    const std::string line =
        text.substr(pos + 1, end == std::string::npos ? std::string::npos : end - pos - 1);
    std::vector<double> row;
    const char* p = line.c_str();
    char* next = nullptr;
    for (double v = std::strtod(p, &next); next != p; v = std::strtod(p, &next)) {
      row.push_back(v);
      p = next;
    }
    if (!row.empty()) rows.push_back(std::move(row));
    pos = end;
  }
  return rows;
}

// How many times a rotation channel changes by more than 180 degrees from one frame to the next.
int euler_jumps(const Skeleton& sk, const std::vector<std::vector<double>>& rows) {
  int jumps = 0;
  int col = 0;
  for (const Joint& j : sk.joints)
    for (Channel c : j.channels) {
      if (channel_is_rotation(c))
        for (size_t f = 1; f < rows.size(); ++f)
          if (std::abs(rows[f][col] - rows[f - 1][col]) > 180.0) ++jumps;
      ++col;
    }
  return jumps;
}
}  // namespace

TEST_CASE("all Bandai clips read fast: 22 joints, 6 channels each, 30 fps") {
  MANIMO_REQUIRE_BANDAI(dir);
  const auto files = test::bandai_files();
  REQUIRE(files.size() == 92);
  std::vector<std::string> texts;
  size_t bytes = 0;
  for (const auto& f : files) {
    auto t = read_file(f);
    REQUIRE(t.ok());
    bytes += t->size();
    texts.push_back(std::move(*t));
  }
  long long frames = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const auto r = parse_bvh(texts[i], files[i]);
    REQUIRE_MESSAGE(r.ok(), r.error());
    CHECK(r->warnings.empty());
    const Motion& m = r->motion;
    CHECK(m.joint_count() == 22);
    CHECK(m.skeleton().channel_count() == 132);
    CHECK(m.skeleton().joints[0].name == "joint_Root");
    CHECK(m.skeleton().joints[1].name == "Hips");
    CHECK(m.fps() == doctest::Approx(30.0).epsilon(1e-5));
    CHECK(m.frame_count >= 46);
    frames += m.frame_count;
  }
  // Speed: bench/bench_bvh.cpp (BM_BvhParse_Manimo, BM_BvhRead_Manimo).
  MESSAGE("parsed " << files.size() << " files, " << bytes / 1e6 << " MB, " << frames << " frames");
}

TEST_CASE("Bandai: the Hips position channels are absolute and replace the ~93 cm OFFSET") {
  MANIMO_REQUIRE_BANDAI(dir);
  const auto r = read_bvh(dir + "/dataset-2_walk_normal_001.bvh");
  REQUIRE_MESSAGE(r.ok(), r.error());
  const Motion& m = r->motion;
  const Joint& hips = m.skeleton().joints[1];
  CHECK(hips.offset.y() == doctest::Approx(93.3139));
  // First frame line: joint_Root's 6 zeros, then Hips 1.120560 93.148800 -543.347000 ...
  CHECK(m.translation(0, 1).x() == doctest::Approx(1.12056));
  CHECK(m.translation(0, 1).y() == doctest::Approx(93.1488));
  CHECK(m.translation(0, 1).z() == doctest::Approx(-543.347));
  const WorldPose pose = forward_kinematics(m, 0);
  CHECK(pose.positions[1].y() == doctest::Approx(93.1488));  // not 93 + 93
}

TEST_CASE("Bandai: bone lengths stay constant over all frames") {
  MANIMO_REQUIRE_BANDAI(dir);
  double worst = 0;
  int bones = 0;
  for (const auto& f : test::bandai_files()) {
    const auto r = read_bvh(f);
    REQUIRE_MESSAGE(r.ok(), r.error());
    const Motion& m = r->motion;
    const int n = m.joint_count();
    const auto p = joint_positions_all_frames(m);
    for (int j = 1; j < n; ++j) {
      // Every joint has position channels; only Hips (the body's path below the static
      // joint_Root) moves them, so every other joint is a rigid bone.
      if (m.skeleton().joints[j].name == "Hips") continue;
      ++bones;
      const int parent = m.skeleton().joints[j].parent;
      const double first = (p[j] - p[parent]).norm();
      CHECK(first == doctest::Approx(m.translation(0, j).norm()));
      for (int fr = 1; fr < m.frame_count; ++fr) {
        const size_t base = static_cast<size_t>(fr) * n;
        worst = std::max(worst, std::abs((p[base + j] - p[base + parent]).norm() - first));
      }
    }
  }
  MESSAGE("largest bone length change over all frames ("
          << bones << " bones in 92 files): " << worst << " cm");
  CHECK(bones == 92 * 20);
  // The files store positions with 6 digits; the constant channels give constant lengths.
  CHECK(worst < 1e-3);
}

TEST_CASE("Bandai: read -> write -> read is FK-equivalent on every file") {
  MANIMO_REQUIRE_BANDAI(dir);
  const auto files = test::bandai_files();
  REQUIRE(files.size() == 92);
  double worst = 0;
  std::string worst_file;
  int jumps_before = 0, jumps_after = 0, position_mismatches = 0, unstable = 0;
  for (const auto& f : files) {
    const auto a = read_bvh(f);
    REQUIRE_MESSAGE(a.ok(), a.error());
    const std::string text = format_bvh(a->motion);
    const auto b = parse_bvh(text, f + " (rewritten)");
    REQUIRE_MESSAGE(b.ok(), b.error());
    CHECK(b->warnings.empty());
    const Motion& ma = a->motion;
    const Motion& mb = b->motion;
    CHECK(skeleton_difference(ma.skeleton(), mb.skeleton()) == "");
    CHECK(mb.frame_time_s == ma.frame_time_s);
    REQUIRE(mb.frame_count == ma.frame_count);
    for (int j = 0; j < ma.joint_count(); ++j) {
      CHECK(mb.skeleton().joints[j].offset == ma.skeleton().joints[j].offset);
      CHECK(mb.skeleton().joints[j].end_site_offset == ma.skeleton().joints[j].end_site_offset);
      CHECK(mb.skeleton().joints[j].has_end_site == ma.skeleton().joints[j].has_end_site);
    }
    const auto original = read_file(f);
    REQUIRE(original.ok());
    const auto rows_before = frame_values(*original), rows_after = frame_values(text);
    REQUIRE(rows_after.size() == static_cast<size_t>(ma.frame_count));
    // Position channels are copied, not recomputed: the very same numbers come back.
    int col = 0;
    for (const Joint& j : ma.skeleton().joints)
      for (Channel c : j.channels) {
        if (channel_is_position(c))
          for (size_t fr = 0; fr < rows_after.size(); ++fr)
            if (rows_after[fr][col] != rows_before[fr][col]) ++position_mismatches;
        ++col;
      }
    // Converting again changes nothing: the angles chosen are stable.
    if (format_bvh(mb) != text) ++unstable;
    jumps_before += euler_jumps(ma.skeleton(), rows_before);
    jumps_after += euler_jumps(ma.skeleton(), rows_after);
    const double d = max_position_difference(ma, mb);
    if (d > worst) {
      worst = d;
      worst_file = f;
    }
  }
  MESSAGE("max FK joint position difference after the round trip over 92 files: "
          << worst << " cm (" << worst_file << ")");
  CHECK(worst < 1e-4);
  MESSAGE("Euler channel jumps > 180 degrees between frames: " << jumps_before << " in the files, "
                                                               << jumps_after << " after writing");
  CHECK(jumps_after == 0);
  CHECK(position_mismatches == 0);
  CHECK(unstable == 0);
}
