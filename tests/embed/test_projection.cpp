// Out-of-sample projection: a sample projected with its own distances lands on itself;
// held-out points of a known manifold land where they belong; held-out Bandai walks land
// beside clips of their own style.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/bvh/bvh.h"
#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/embed/projection.h"
#include "core/prep/preprocess.h"
#include "procrustes.h"
#include "python_reference.h"
#include "read_clips.h"
#include "test_support.h"

using namespace manimo;

namespace {
constexpr double kPi = 3.14159265358979323846;

Eigen::VectorXd distances_to(const Eigen::MatrixXd& pts, const Eigen::RowVectorXd& x) {
  return (pts.rowwise() - x).rowwise().norm();
}

// Swiss roll points and their unrolled (arc length, height) coordinates.
void swiss_roll(int n, unsigned seed, Eigen::MatrixXd& pts, Eigen::MatrixXd& flat) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ut(1.5 * kPi, 4.5 * kPi), uh(0, 20);
  auto arc = [](double t) { return 0.5 * (t * std::sqrt(1 + t * t) + std::asinh(t)); };
  pts.resize(n, 3);
  flat.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = ut(rng), h = uh(rng);
    pts.row(i) << t * std::cos(t), h, t * std::sin(t);
    flat.row(i) << arc(t), h;
  }
}

std::string style_of(const std::string& name) {
  const size_t at = name.find("walk_");
  const std::string rest = name.substr(at + 5);
  return rest.substr(0, rest.find('_'));
}

// Sample `out` held out of the distance matrix d: the others' indices, their distances to
// each other and their distances to the held-out sample.
struct HeldOut {
  std::vector<int> keep;
  Eigen::MatrixXd distances;
  Eigen::VectorXd to_held_out;
};
HeldOut hold_out(const Eigen::MatrixXd& d, int out) {
  const int n = static_cast<int>(d.rows());
  HeldOut h;
  for (int i = 0; i < n; ++i)
    if (i != out) h.keep.push_back(i);
  h.distances.resize(n - 1, n - 1);
  h.to_held_out.resize(n - 1);
  for (int a = 0; a < n - 1; ++a) {
    h.to_held_out[a] = d(out, h.keep[a]);
    for (int b = 0; b < n - 1; ++b) h.distances(a, b) = d(h.keep[a], h.keep[b]);
  }
  return h;
}
}  // namespace

TEST_CASE("projecting a training sample returns its own coordinates") {
  Eigen::MatrixXd pts, flat;
  swiss_roll(400, 11, pts, flat);
  IsomapOptions o;
  o.neighbors = 8;
  auto space = isomap(pairwise_distances(pts), o);
  REQUIRE(space.ok());
  const ProjectionModel model = make_projection_model(*space);
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    auto p = project_out_of_sample(model, distances_to(pts, pts.row(i)));
    REQUIRE(p.ok());
    CHECK(p->nearest == i);
    CHECK(p->nearest_distance == 0.0);
    worst = std::max(worst, (p->coords.transpose() - space->coords.row(i)).norm());
  }
  const double extent = space->coords.cwiseAbs().maxCoeff();
  MESSAGE("largest self-projection error: ", worst, " (coordinates up to ", extent, ")");
  CHECK(worst < 1e-9 * extent);
}

TEST_CASE("held-out points of a Swiss roll land where they belong on the unrolled sheet") {
  Eigen::MatrixXd all, flat_all;
  swiss_roll(1000, 12, all, flat_all);
  const int train = 950;
  const Eigen::MatrixXd pts = all.topRows(train), flat = flat_all.topRows(train);
  IsomapOptions o;
  o.neighbors = 10;
  auto space = isomap(pairwise_distances(pts), o);
  REQUIRE(space.ok());
  // The rigid motion taking the embedding onto the true sheet, fitted on the training set.
  const Eigen::RowVectorXd mean_y = space->coords.colwise().mean(), mean_t = flat.colwise().mean();
  const Eigen::MatrixXd y = space->coords.rowwise() - mean_y, t = flat.rowwise() - mean_t;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(y.transpose() * t,
                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix2d r = svd.matrixU() * svd.matrixV().transpose();
  const double train_rms = std::sqrt((t - y * r).squaredNorm() / train);

  const ProjectionModel model = make_projection_model(*space);
  double sum_sq = 0;
  for (int i = train; i < 1000; ++i) {
    auto p = project_out_of_sample(model, distances_to(pts, all.row(i)));
    REQUIRE(p.ok());
    const Eigen::RowVector2d placed = (p->coords.transpose() - mean_y) * r + mean_t;
    sum_sq += (placed - flat_all.row(i)).squaredNorm();
  }
  const double held_rms = std::sqrt(sum_sq / (1000 - train));
  MESSAGE("Swiss roll (sheet 88 x 20): training RMS error ", train_rms, ", held-out RMS error ",
          held_rms);
  CHECK(held_rms < 2.0 * train_rms + 0.5);  // as well placed as the training points themselves
}

TEST_CASE("projection input errors") {
  Eigen::MatrixXd pts(5, 1);
  pts << 0, 1, 2, 4, 7;
  auto space = isomap(pairwise_distances(pts), IsomapOptions{});
  REQUIRE(space.ok());
  const ProjectionModel model = make_projection_model(*space);
  CHECK(project_out_of_sample(model, Eigen::VectorXd::Zero(4)).error() ==
        "projection: got 4 distances for a space of 5 samples");
  Eigen::VectorXd bad = Eigen::VectorXd::Ones(5);
  bad[3] = -1;
  CHECK(project_out_of_sample(model, bad).error() ==
        "projection: distance to sample 3 is not a finite distance");
}

TEST_CASE("Bandai walks: each held-out clip lands beside clips of its own style") {
  const std::vector<std::string> files = test::bandai_files("_walk_");
  if (files.size() != 35) {
    MESSAGE("SKIPPED: ../shared/data/bandai is absent; this test needs the 35 real walks");
    return;
  }
  const std::vector<SourceClip> clips = test::read_clips(files);
  auto set = preprocess(clips, PreprocessOptions{});
  REQUIRE(set.ok());
  const Eigen::MatrixXd features = feature_matrix(*set);
  const Eigen::MatrixXd d = pairwise_distances(features);
  const int n = 35;
  int same_style = 0;
  for (int out = 0; out < n; ++out) {
    const HeldOut h = hold_out(d, out);
    auto space = isomap(h.distances, IsomapOptions{});
    REQUIRE(space.ok());
    auto p = project_out_of_sample(make_projection_model(*space), h.to_held_out);
    REQUIRE(p.ok());
    // The training clip nearest to the projected point in the 2-D space.
    Eigen::Index nearest = 0;
    (space->coords.rowwise() - p->coords.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
    const std::string a = style_of(set->clips[out].name),
                      b = style_of(set->clips[h.keep[nearest]].name);
    same_style += a == b;
    if (a != b)
      MESSAGE("held out ", set->clips[out].name, ": nearest in 2-D is ",
              set->clips[h.keep[nearest]].name);
  }
  MESSAGE("held-out walks whose 2-D nearest clip has their style: ", same_style, " / 35");
  CHECK(same_style >= 33);

  // The same projection by scikit-learn (Isomap.fit on 34 clips, then .transform).
  MANIMO_REQUIRE_SKLEARN(py, "the scikit-learn comparison");
  const std::string dir = test::temp_dir("projection-sklearn");
  std::string dcsv = "name";
  for (const auto& c : set->clips) dcsv += "," + c.name;
  dcsv += "\n";
  for (int i = 0; i < n; ++i) {
    dcsv += set->clips[i].name;
    for (int j = 0; j < n; ++j) dcsv += "," + test::csv_number(d(i, j));
    dcsv += "\n";
  }
  std::ofstream(dir + "/D.csv") << dcsv;
  for (const int out : {0, 17, 34}) {
    const HeldOut h = hold_out(d, out);
    IsomapOptions o;
    o.neighbors = 6;
    auto space = isomap(h.distances, o);
    REQUIRE(space.ok());
    auto p = project_out_of_sample(make_projection_model(*space), h.to_held_out);
    REQUIRE(p.ok());
    std::string y = "name,x1,x2\n";
    for (int a = 0; a < n - 1; ++a)
      y += set->clips[h.keep[a]].name + "," + test::csv_number(space->coords(a, 0)) + "," +
           test::csv_number(space->coords(a, 1)) + "\n";
    std::ofstream(dir + "/Y.csv") << y;
    std::ofstream(dir + "/P.csv") << "name,x1,x2\n"
                                  << set->clips[out].name << "," << test::csv_number(p->coords[0])
                                  << "," << test::csv_number(p->coords[1]) << "\n";
    std::string result;
    const int rc =
        test::run_command(py + " '" + test::source_dir() + "/scripts/isomap_reference.py' '" + dir +
                              "/D.csv' '" + dir + "/Y.csv' --neighbors 6 --dims 2 --holdout " +
                              set->clips[out].name + " --projected '" + dir + "/P.csv'",
                          result);
    MESSAGE("held out ", set->clips[out].name, ": ", result);
    CHECK(rc == 0);
    CHECK(result.find("\"projection_error\"") != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}
