// A Z-up copy and a metre copy of the 35 Bandai walks (made here, never committed) build
// the space the Y-up centimetre originals build, and synthesise upright walks. The copies
// use Blender's mapping of a default BVH import ((x, y, z) -> (x, -z, y)), written here
// independently of the code under test.
#include <doctest/doctest.h>

#include <filesystem>

#include "core/bvh/bvh.h"
#include "core/bvh/clip_file.h"
#include "core/bvh/clip_inputs.h"
#include "core/motion/kinematics.h"
#include "core/space/space_builder.h"
#include "core/space/synthesis.h"
#include "procrustes.h"
#include "restyled_motion.h"
#include "test_support.h"

using namespace manimo;
namespace fs = std::filesystem;

namespace {

using test::restyled;

std::vector<std::string> write_copies(const std::vector<std::string>& files, const std::string& dir,
                                      const Eigen::Matrix3d& rotation, double scale) {
  std::vector<std::string> out;
  for (const std::string& f : files) {
    auto r = read_bvh(f);
    REQUIRE(r.ok());
    const std::string path = dir + "/" + fs::path(f).filename().string();
    REQUIRE(write_bvh(path, restyled(r->motion, rotation, scale)).ok());
    out.push_back(path);
  }
  return out;
}

}  // namespace

TEST_CASE(
    "Z-up and metre copies of the Bandai walks build the Y-up space, with upright synthesis") {
  MANIMO_REQUIRE_BANDAI(bandai);
  const std::vector<std::string> walks = test::bandai_files("_walk_");
  REQUIRE(walks.size() == 35);
  const Eigen::Matrix3d z_up =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const std::string zdir = test::temp_dir("convention_zup"), mdir = test::temp_dir("convention_m");
  const auto z_files = write_copies(walks, zdir, z_up, 1.0);
  const auto m_files = write_copies(walks, mdir, Eigen::Matrix3d::Identity(), 0.01);

  std::vector<std::string> warnings, notes;
  auto y_clips = read_source_clips(walks, warnings, notes);
  REQUIRE(y_clips.ok());
  CHECK(notes.empty());
  auto z_clips = read_source_clips(z_files, warnings, notes);
  REQUIRE(z_clips.ok());
  REQUIRE(notes.size() == 35);  // one per clip
  CHECK(notes[0].rfind(z_files[0] + ": Z-up, cm (detected: body ", 0) == 0);
  CHECK(notes[0].find(" cm tall); converted to Y-up, cm") != std::string::npos);
  notes.clear();
  auto m_clips = read_source_clips(m_files, warnings, notes);
  REQUIRE(m_clips.ok());
  REQUIRE(notes.size() == 35);
  CHECK(notes[0].find(": Y-up, m (detected: body 1.") != std::string::npos);
  CHECK(notes[0].find(" m tall); converted to Y-up, cm") != std::string::npos);

  SpaceParameters p;
  p.samples = 0;
  auto y = build_space(*y_clips, p);
  auto z = build_space(*z_clips, p);
  auto m = build_space(*m_clips, p);
  REQUIRE_MESSAGE(y.ok(), y.error());
  REQUIRE_MESSAGE(z.ok(), z.error());
  REQUIRE_MESSAGE(m.ok(), m.error());
  CHECK(z->source_convention == ClipConvention{UpAxis::Z, LengthUnit::Centimetre});
  CHECK(m->source_convention == ClipConvention{UpAxis::Y, LengthUnit::Metre});
  const double ez = test::procrustes_error(y->coords, z->coords);
  const double em = test::procrustes_error(y->coords, m->coords);
  MESSAGE("clip coordinates vs the Y-up build, relative Procrustes error: Z-up "
          << ez << ", metres " << em);
  CHECK(ez < 1e-6);
  CHECK(em < 1e-6);

  // Synthesis at the same places of each space: the hips stand at the Y-up result's height
  // (internally Y up), and the written files are in their sources' conventions.
  const int hips = y->skeleton.find("Hips");
  const int head = y->skeleton.find("Head");
  REQUIRE(hips >= 0);
  double worst_height = 0;
  for (int i = 0; i + 1 < y->clip_count(); i += 5) {
    const Eigen::VectorXd py = 0.5 * (y->coords.row(i) + y->coords.row(i + 1)).transpose();
    auto sy = synthesize(*y, py);
    REQUIRE(sy.ok());
    for (const Space* s : {&*z, &*m}) {
      // The same point, carried over by the Procrustes fit of the clip coordinates.
      const Eigen::VectorXd ps = 0.5 * (s->coords.row(i) + s->coords.row(i + 1)).transpose();
      auto ss = synthesize(*s, ps);
      REQUIRE(ss.ok());
      for (int f = 0; f < sy->motion.frame_count; f += 7) {
        const WorldPose a = forward_kinematics(sy->motion, f),
                        b = forward_kinematics(ss->motion, f);
        worst_height =
            std::max(worst_height, std::abs(a.positions[hips].y() - b.positions[hips].y()));
        CHECK(b.positions[head].y() > b.positions[hips].y() + 30);  // upright
      }
    }
  }
  MESSAGE("hips height, Z-up and metre builds vs the Y-up build: worst " << worst_height << " cm");
  CHECK(worst_height < 1.0);
}
