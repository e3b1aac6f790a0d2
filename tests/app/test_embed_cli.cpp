// `manimo embed` end to end on small generated clips: the CSV formats, input order and
// folder expansion, that D.csv is exactly what ISOMAP was fed, and every input error.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/bvh/bvh.h"
#include "core/embed/isomap.h"
#include "procrustes.h"
#include "synthetic_gait.h"
#include "test_support.h"

using namespace manimo;
namespace fs = std::filesystem;

namespace {
std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

Eigen::MatrixXd numbers(const std::vector<std::vector<std::string>>& rows) {
  Eigen::MatrixXd m(rows.size() - 1, rows[1].size() - 1);
  for (size_t i = 1; i < rows.size(); ++i)
    for (size_t j = 1; j < rows[i].size(); ++j) m(i - 1, j - 1) = std::stod(rows[i][j]);
  return m;
}

std::string last_line(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const size_t at = t.rfind('\n');
  return at == std::string::npos ? t : t.substr(at + 1);
}

// Five one-shot arm raises of different heights, written as BVH files named `names`.
std::vector<std::string> write_clips(const std::string& dir,
                                     const std::vector<std::string>& names) {
  std::vector<std::string> paths;
  double height = 0.5;
  for (const auto& n : names) {
    const std::string p = dir + "/" + n + ".bvh";
    REQUIRE(write_bvh(p, test::make_arm_raise(40, height)).ok());
    height += 0.2;
    paths.push_back(p);
  }
  return paths;
}
}  // namespace

TEST_CASE("embed writes Y.csv and D.csv in input order; D.csv is exactly what ISOMAP was fed") {
  const std::string dir = test::temp_dir("embed");
  const auto paths = write_clips(dir, {"e", "b", "d", "a", "c"});
  std::string args;
  for (const auto& p : paths) args += "'" + p + "' ";
  const auto r = test::run_manimo("embed " + args + "--cycle none --neighbors 3 --coords '" + dir +
                                  "/Y.csv' --distances '" + dir + "/D.csv'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());  // progress goes to stderr
  CHECK(r.err.find("embed: read 5 clips") != std::string::npos);

  const auto y = read_csv(dir + "/Y.csv");
  REQUIRE(y.size() == 6);
  CHECK(y[0] == std::vector<std::string>{"name", "x1", "x2"});
  const std::vector<std::string> order = {"e", "b", "d", "a", "c"};
  for (int i = 0; i < 5; ++i) CHECK(y[i + 1][0] == order[i]);

  const auto d = read_csv(dir + "/D.csv");
  REQUIRE(d.size() == 6);
  CHECK(d[0] == std::vector<std::string>{"name", "e", "b", "d", "a", "c"});
  const Eigen::MatrixXd dm = numbers(d);
  CHECK(dm.diagonal().cwiseAbs().maxCoeff() == 0.0);
  CHECK((dm - dm.transpose()).cwiseAbs().maxCoeff() == 0.0);
  // The clips differ only in raise height, ordered e(0.5) b(0.7) d(0.9) a(1.1) c(1.3).
  CHECK(dm(0, 1) < dm(0, 2));
  CHECK(dm(0, 2) < dm(0, 4));

  // Full precision: ISOMAP of the parsed D reproduces the written coordinates.
  IsomapOptions o;
  o.neighbors = 3;
  auto again = isomap(dm, o);
  REQUIRE(again.ok());
  CHECK(test::procrustes_error(again->coords, numbers(y)) < 1e-12);
  fs::remove_all(dir);
}

TEST_CASE("embed expands folders in sorted order and honours --dims") {
  const std::string dir = test::temp_dir("embed-folder");
  fs::create_directories(dir + "/clips");
  write_clips(dir + "/clips", {"c3", "a1", "d4", "b2"});
  std::ofstream(dir + "/clips/notes.txt") << "not a clip\n";
  const auto r = test::run_manimo("embed '" + dir + "/clips' --cycle none --dims 3 --coords '" +
                                  dir + "/Y.csv'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto y = read_csv(dir + "/Y.csv");
  REQUIRE(y.size() == 5);
  CHECK(y[0] == std::vector<std::string>{"name", "x1", "x2", "x3"});
  CHECK(y[1][0] == "a1");
  CHECK(y[2][0] == "b2");
  CHECK(y[3][0] == "c3");
  CHECK(y[4][0] == "d4");
  CHECK(!fs::exists(dir + "/D.csv"));
  fs::remove_all(dir);
}

TEST_CASE("embed --print-weights prints the joint weights as CSV") {
  const std::string dir = test::temp_dir("embed-weights");
  write_clips(dir, {"a", "b", "c"});
  const auto r = test::run_manimo("embed '" + dir + "' --cycle none --print-weights");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::istringstream out(r.out);
  std::string line;
  std::getline(out, line);
  CHECK(line == "joint,depth_below_body_root,weight");
  std::vector<std::string> lines;
  while (std::getline(out, line)) lines.push_back(line);
  REQUIRE(lines.size() == 16);  // every joint of the generated skeleton
  CHECK(lines[0] == "joint_Root,-1,0");
  CHECK(lines[1] == "Hips,0,0");
  CHECK(lines[2] == "Spine,1,1");
  CHECK(lines[3] == "Head,2,0.5");
  CHECK(lines[5] == "LowerArm_L,3,0.333333");
  CHECK(lines[11] == "Toes_L,4,0.25");
  fs::remove_all(dir);
}

TEST_CASE("embed input errors are one clear line, and no output file is left behind") {
  const std::string dir = test::temp_dir("embed-errors");
  const auto paths = write_clips(dir, {"a", "b", "c"});
  const std::string coords = " --coords '" + dir + "/Y.csv'";

  auto r = test::run_manimo("embed '" + dir + "/missing.bvh'" + coords);
  CHECK(r.exit_code == 1);
  CHECK(last_line(r.err) == dir + "/missing.bvh: no such file or folder");

  fs::create_directories(dir + "/empty");
  r = test::run_manimo("embed '" + dir + "/empty'" + coords);
  CHECK(r.exit_code == 1);
  CHECK(last_line(r.err) ==
        dir + "/empty: no clip files (.bvh, .fbx, .gltf, .glb, .dae) in this folder");

  r = test::run_manimo("embed '" + paths[0] + "' '" + paths[1] + "'" + coords);
  CHECK(r.exit_code == 1);
  CHECK(last_line(r.err).find("at least 3") != std::string::npos);

  r = test::run_manimo("embed '" + dir + "' --cycle none");
  CHECK(r.exit_code == 1);
  CHECK(last_line(r.err) == "embed: --coords Y.csv is required");

  std::ofstream(dir + "/broken.bvh") << "HIERARCHY\nROOT x\n{\n";
  r = test::run_manimo("embed '" + dir + "/broken.bvh' '" + paths[0] + "' '" + paths[1] + "'" +
                       coords);
  CHECK(r.exit_code == 1);
  CHECK(last_line(r.err).rfind(dir + "/broken.bvh:", 0) == 0);  // FILE:LINE: ...
  fs::remove(dir + "/broken.bvh");

  r = test::run_manimo("embed '" + dir + "' --cycle sometimes" + coords);
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("--cycle") != std::string::npos);

  r = test::run_manimo("embed '" + dir + "' --dims 0" + coords);
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("--dims") != std::string::npos);

  // Three clips cannot hold a 3-D ISOMAP (it needs dims + 1 = 4).
  r = test::run_manimo("embed '" + dir + "' --cycle none --dims 3" + coords);
  CHECK(r.exit_code == 1);
  CHECK(last_line(r.err) == "ISOMAP in 3 dimensions needs at least 4 clips, got 3");

  r = test::run_manimo("embed '" + dir + "' --cycle none --coords '" + dir + "/no/such/dir/Y.csv'");
  CHECK(r.exit_code == 1);
  CHECK(last_line(r.err).find(dir + "/no/such/dir/Y.csv") != std::string::npos);

  CHECK(!fs::exists(dir + "/Y.csv"));
  fs::remove_all(dir);
}
