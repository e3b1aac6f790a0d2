#include "core/embed/neighbor_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/base/parallel_for.h"

namespace manimo {

namespace {
NeighborGraph from_lists(const Eigen::MatrixXd& distances,
                         const std::vector<std::vector<int>>& lists) {
  return graph_from_lists(lists, [&distances](int lo, int hi) { return distances(lo, hi); });
}
}  // namespace

namespace {
// The k nearest of node `self` in one pass over its column (= its row: the matrix is
// symmetric, and a column is contiguous), as indices into `out`. `best` stays sorted by
// (distance, index); a later index never displaces an equal distance, so ties go to the
// lower index.
void k_nearest(const double* col, int n, int self, int k, std::vector<std::pair<double, int>>& best,
               std::vector<int>& out) {
  best.clear();
  auto offer = [&](int j) {
    if (j == self) return;
    const double dj = col[j];
    if (static_cast<int>(best.size()) == k) {
      if (!(dj < best.back().first)) return;
      best.pop_back();
    }
    best.insert(std::upper_bound(best.begin(), best.end(), std::make_pair(dj, j)), {dj, j});
  };
  int j = 0;
  for (; j < n && static_cast<int>(best.size()) < k; ++j) offer(j);
  // Once k are held, a block of entries is offered one by one only when one of them beats
  // the k-th (a vectorised test; most blocks of a large column have none): the same offers
  // that change `best`, in the same order.
  constexpr int kBlock = 8;
  for (; j + kBlock <= n; j += kBlock) {
    const double worst = best.back().first;
    bool any = false;
    for (int t = 0; t < kBlock; ++t) any |= col[j + t] < worst;
    if (any)
      for (int t = 0; t < kBlock; ++t) offer(j + t);
  }
  for (; j < n; ++j) offer(j);
  for (const auto& b : best) out.push_back(b.second);
}
}  // namespace

NeighborGraph knn_graph(const Eigen::MatrixXd& distances, int k) {
  const int n = static_cast<int>(distances.rows());
  k = std::min(std::max(k, 1), n - 1);  // 0 for a single node: no edges
  std::vector<std::vector<int>> lists(n);
  if (k > 0) {
    // Columns in stripes, each node's list written by one task: the same lists on any
    // number of threads. Threads from 512 nodes, where a stripe is worth a thread start.
    constexpr int kStripe = 64, kThreadedFrom = 512;
    parallel_for((n + kStripe - 1) / kStripe,
                 [&](int stripe) {
                   std::vector<std::pair<double, int>> best;
                   for (int i = stripe * kStripe; i < std::min(n, (stripe + 1) * kStripe); ++i)
                     k_nearest(distances.col(i).data(), n, i, k, best, lists[i]);
                 },
                 n >= kThreadedFrom ? default_thread_count() : 1);
  }
  return from_lists(distances, lists);
}

NeighborGraph epsilon_graph(const Eigen::MatrixXd& distances, double epsilon) {
  const int n = static_cast<int>(distances.rows());
  std::vector<std::vector<int>> lists(n);
  for (int j = 0; j < n; ++j) {  // column by column: contiguous reads
    const double* col = distances.col(j).data();
    for (int i = 0; i < j; ++i)
      if (col[i] <= epsilon) lists[i].push_back(j);
  }
  return from_lists(distances, lists);
}

int connected_components(const NeighborGraph& graph, std::vector<int>* labels) {
  const int n = graph.node_count;
  std::vector<int> label(n, -1), stack;
  int count = 0;
  for (int s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    label[s] = count;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
        const int v = graph.targets[e];
        if (label[v] < 0) {
          label[v] = count;
          stack.push_back(v);
        }
      }
    }
    ++count;
  }
  if (labels) *labels = std::move(label);
  return count;
}

int default_neighbor_count(int n) {
  const int k = std::clamp(static_cast<int>(std::lround(std::sqrt(static_cast<double>(n)))), 4, 12);
  return std::max(1, std::min(k, n - 1));
}

}  // namespace manimo
