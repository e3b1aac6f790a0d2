// `manimo embed --from-distances / --from-points` end to end: the coordinates equal the
// in-process isomap() and landmark_isomap() of the same matrix, --json carries every stage,
// and each misuse is a one-line error.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/embed/isomap.h"
#include "core/embed/landmark_isomap.h"
#include "core/embed/matrix_file.h"
#include "core/embed/neighbor_graph.h"
#include "point_sets.h"
#include "procrustes.h"
#include "test_support.h"

using namespace manimo;

namespace {
Eigen::MatrixXd roll_points(int n) { return test::swiss_roll(n, 21); }

void write_csv(const std::string& path, const Eigen::MatrixXd& m) {
  std::ofstream f(path);
  f.precision(17);
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) f << m(i, j) << (j + 1 < m.cols() ? "," : "\n");
}
}  // namespace

TEST_CASE("manimo embed --from-distances equals isomap() and prints its stage timings") {
  const std::string dir = test::temp_dir("cli_embed_matrix");
  const Eigen::MatrixXd p = roll_points(300);
  Eigen::MatrixXd d(p.rows(), p.rows());
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (Eigen::Index j = 0; j < p.rows(); ++j) d(i, j) = (p.row(i) - p.row(j)).norm();
  write_csv(dir + "/d.csv", d);
  const auto r = test::run_manimo("embed --from-distances " + dir + "/d.csv --coords " + dir +
                                  "/y.csv --neighbors 8 --json");
  REQUIRE(r.exit_code == 0);
  const auto timing = nlohmann::json::parse(r.out);
  for (const char* key : {"load", "graph", "geodesic", "mds", "total"}) {
    CAPTURE(key);
    REQUIRE(timing.contains(key));
    CHECK(timing[key].get<double>() >= 0);
    CHECK(timing["cpu"].contains(key));
  }
  CHECK(timing["n"] == 300);
  CHECK(timing["neighbors"] == 8);
  // The name column holds row indices, numbers too: drop it.
  auto read_coords = [](const std::string& path) {
    const Eigen::MatrixXd m = read_matrix_file(path).value();
    return Eigen::MatrixXd(m.rightCols(m.cols() - 1));
  };
  const Eigen::MatrixXd y = read_coords(dir + "/y.csv");
  IsomapOptions io;
  io.neighbors = 8;
  auto expect = isomap(read_matrix_file(dir + "/d.csv").value(), io);
  REQUIRE(expect);
  REQUIRE(y.rows() == 300);
  REQUIRE(y.cols() == 2);
  CHECK((y - expect->coords).cwiseAbs().maxCoeff() < 1e-12 * expect->coords.cwiseAbs().maxCoeff());

  SUBCASE("--landmarks on points") {
    write_csv(dir + "/x.csv", p);
    const auto l = test::run_manimo("embed --from-points " + dir + "/x.csv --coords " + dir +
                                    "/yl.csv --neighbors 8 --landmarks 40 --json");
    REQUIRE(l.exit_code == 0);
    CHECK(nlohmann::json::parse(l.out)["landmarks"] == 40);
    const Eigen::MatrixXd yl = read_coords(dir + "/yl.csv");
    auto lm = landmark_isomap(knn_graph_of_points(p, 8), 40, 2);
    REQUIRE(lm);
    CHECK((yl - lm->coords).cwiseAbs().maxCoeff() < 1e-9 * lm->coords.cwiseAbs().maxCoeff());
    CHECK(test::procrustes_error(expect->coords, yl) < 0.1);  // 40 landmarks of 300
  }
}

TEST_CASE("manimo embed --from-distances: one-line errors") {
  const std::string dir = test::temp_dir("cli_embed_matrix_errors");
  write_csv(dir + "/rect.csv", Eigen::MatrixXd::Ones(3, 4));
  auto rect =
      test::run_manimo("embed --from-distances " + dir + "/rect.csv --coords " + dir + "/y.csv");
  CHECK(rect.exit_code == 1);
  CHECK(rect.err == "embed: " + dir + "/rect.csv: a distance matrix must be square, got 3 x 4\n");
  auto none =
      test::run_manimo("embed --from-distances " + dir + "/absent.npy --coords " + dir + "/y.csv");
  CHECK(none.exit_code == 1);
  CHECK(none.err == "embed: " + dir + "/absent.npy: cannot open the file\n");
  auto both = test::run_manimo("embed --from-distances " + dir +
                               "/rect.csv --neighbors 3 --epsilon 1 --coords " + dir + "/y.csv");
  CHECK(both.exit_code == 1);
  CHECK(both.err == "embed: give --neighbors or --epsilon, not both\n");
  auto clips = test::run_manimo("embed a.bvh --from-distances " + dir + "/rect.csv --coords " +
                                dir + "/y.csv");
  CHECK(clips.exit_code != 0);
  CHECK(clips.err.find("not both") != std::string::npos);
}
