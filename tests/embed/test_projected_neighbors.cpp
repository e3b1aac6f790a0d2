// Neighbour lists through a principal-subspace projection equal the all-pairs ones: rows near
// a low-dimensional subspace (as the dense samples of a space are), with exact duplicates and
// ties, against a brute force over direct distances written here.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "core/embed/large_isomap.h"
#include "core/embed/projected_neighbors.h"

using namespace manimo;

namespace {

// n rows of length d: points of a `rank`-dimensional subspace plus noise of size `noise`.
Eigen::MatrixXd near_subspace(int n, int d, int rank, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd basis(rank, d), coef(n, rank), out(n, d);
  for (int i = 0; i < rank; ++i)
    for (int j = 0; j < d; ++j) basis(i, j) = g(rng);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < rank; ++j) coef(i, j) = g(rng);
  out = coef * basis;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) out(i, j) += noise * g(rng);
  return out;
}

// Each row's k nearest, from direct distances, the lower index first on ties.
std::vector<std::vector<int>> brute_nearest(const Eigen::MatrixXd& rows, int k) {
  const int n = static_cast<int>(rows.rows());
  const Eigen::MatrixXd cols = rows.transpose();
  std::vector<std::vector<int>> lists(n);
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<double, int>> c;
    for (int j = 0; j < n; ++j)
      if (j != i) c.emplace_back((cols.col(i) - cols.col(j)).squaredNorm(), j);
    std::sort(c.begin(), c.end());
    for (int m = 0; m < k; ++m) lists[i].push_back(c[m].second);
  }
  return lists;
}

int differing_lists(const std::vector<std::vector<int>>& a,
                    const std::vector<std::vector<int>>& b) {
  int differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
  return differ;
}

}  // namespace

TEST_CASE("rows near a subspace: the projected k-NN lists are the all-pairs ones") {
  // Noise large enough that the nearest rows in the projection are not always the nearest.
  Eigen::MatrixXd rows = near_subspace(1500, 300, 4, 0.05, 1);
  // Exact duplicates and a tie: rows 10 and 11 copy row 5; row 12 copies row 6.
  rows.row(10) = rows.row(5);
  rows.row(11) = rows.row(5);
  rows.row(12) = rows.row(6);
  const RowProjection plan = projected_neighbors_plan(rows.transpose());
  REQUIRE(plan.basis.cols() > 0);
  CHECK(plan.kept_variance > 0.999);
  // The basis is orthonormal, which the distance bound rests on.
  const Eigen::MatrixXd gram = plan.basis.transpose() * plan.basis;
  CHECK((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff() < 1e-12);
  const auto slow48 = brute_nearest(rows, 48);
  const int wrong_in_projection = differing_lists(brute_nearest(plan.projected, 12), [&] {
    auto l = slow48;
    for (auto& x : l) x.resize(12);
    return l;
  }());
  MESSAGE("k = 12 lists the projection alone gets wrong: " << wrong_in_projection << " of 1500");
  CHECK(wrong_in_projection > 0);
  for (int k : {1, 12, 48}) {
    const auto fast = nearest_rows(rows, k);  // dispatches to the projected form
    auto slow = slow48;
    for (auto& l : slow) l.resize(k);
    CAPTURE(k);
    CHECK(differing_lists(fast, slow) == 0);
    CHECK(fast == nearest_rows_projected(plan, k));
    // The lists' squared distances, handed to the graph, give the very weights it computes.
    std::vector<std::vector<double>> squared;
    const auto with = nearest_rows_projected(plan, k, nullptr, &squared);
    REQUIRE(with == fast);
    REQUIRE(squared.size() == with.size());
    int unequal = 0;
    for (size_t i = 0; i < with.size(); ++i)
      for (size_t c = 0; c < with[i].size(); ++c)
        unequal += squared[i][c] != (plan.by_column.col(static_cast<Eigen::Index>(i)) -
                                     plan.by_column.col(with[i][c]))
                                        .squaredNorm();
    CHECK(unequal == 0);
    const NeighborGraph computed = graph_of_column_lists(plan.by_column, with, k);
    const NeighborGraph reused = graph_of_column_lists(plan.by_column, with, k, &squared);
    CHECK(reused.offsets == computed.offsets);
    CHECK(reused.targets == computed.targets);
    CHECK(reused.weights == computed.weights);
  }
  // The duplicates find each other first, the lower index first.
  const auto lists = nearest_rows(rows, 2);
  CHECK(lists[5] == std::vector<int>{10, 11});
  CHECK(lists[10] == std::vector<int>{5, 11});
  CHECK(lists[12][0] == 6);
}

TEST_CASE("rows near a subspace: the projected epsilon lists are the all-pairs ones") {
  const Eigen::MatrixXd rows = near_subspace(1200, 200, 3, 1e-3, 2);
  const RowProjection plan = projected_neighbors_plan(rows.transpose());
  REQUIRE(plan.basis.cols() > 0);
  // An epsilon that gives some tens of neighbours a row.
  const double eps = 0.25 * (rows.row(0) - rows.row(1)).norm();
  const auto fast = rows_within(rows, eps);
  const Eigen::MatrixXd cols = rows.transpose();
  size_t total = 0;
  int differ = 0;
  for (int i = 0; i < static_cast<int>(rows.rows()); ++i) {
    std::vector<int> want;
    for (int j = 0; j < static_cast<int>(rows.rows()); ++j)
      if (j != i && (cols.col(i) - cols.col(j)).norm() <= eps) want.push_back(j);
    differ += fast[i] != want;
    total += want.size();
  }
  MESSAGE("epsilon lists: " << total << " neighbours in all");
  CHECK(total > 1200);
  CHECK(differ == 0);
}

TEST_CASE("rows far from any subspace, few rows or short rows: no projection") {
  CHECK(projected_neighbors_plan(near_subspace(1500, 300, 300, 0.0, 3).transpose()).basis.cols() ==
        0);
  CHECK(projected_neighbors_plan(near_subspace(500, 300, 4, 1e-3, 4).transpose()).basis.cols() ==
        0);
  CHECK(projected_neighbors_plan(near_subspace(1500, 40, 4, 1e-3, 5).transpose()).basis.cols() ==
        0);
}
