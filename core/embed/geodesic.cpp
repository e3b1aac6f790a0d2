#include "core/embed/geodesic.h"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "core/base/parallel_for.h"

namespace manimo {

namespace {
// Single-source Dijkstra with an indexed 4-ary min-heap (decrease-key, so every node is in
// the heap at most once); writes the n distances to `out`. `heap`/`slot` are scratch space.
void dijkstra(const NeighborGraph& g, int source, double* out, std::vector<int>& heap,
              std::vector<int>& slot) {
  const int n = g.node_count;
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) out[i] = inf;
  slot.assign(n, -1);  // position in heap; -2 once settled
  heap.clear();
  auto sift_up = [&](int pos) {
    const int v = heap[pos];
    const double dv = out[v];
    while (pos > 0) {
      const int parent = (pos - 1) >> 2;
      const int p = heap[parent];
      if (out[p] <= dv) break;
      heap[pos] = p;
      slot[p] = pos;
      pos = parent;
    }
    heap[pos] = v;
    slot[v] = pos;
  };
  auto sift_down = [&](int pos) {
    const int size = static_cast<int>(heap.size());
    const int v = heap[pos];
    const double dv = out[v];
    while (true) {
      const int first = 4 * pos + 1;
      if (first >= size) break;
      int best = first;
      const int last = std::min(first + 4, size);
      for (int c = first + 1; c < last; ++c)
        if (out[heap[c]] < out[heap[best]]) best = c;
      if (out[heap[best]] >= dv) break;
      heap[pos] = heap[best];
      slot[heap[pos]] = pos;
      pos = best;
    }
    heap[pos] = v;
    slot[v] = pos;
  };
  out[source] = 0.0;
  heap.push_back(source);
  slot[source] = 0;
  while (!heap.empty()) {
    const int u = heap.front();
    slot[u] = -2;
    heap.front() = heap.back();
    heap.pop_back();
    if (!heap.empty()) sift_down(0);
    const double du = out[u];
    for (int e = g.offsets[u]; e < g.offsets[u + 1]; ++e) {
      const int v = g.targets[e];
      const double nd = du + g.weights[e];
      if (nd < out[v]) {
        out[v] = nd;
        if (slot[v] == -1) {
          heap.push_back(v);
          sift_up(static_cast<int>(heap.size()) - 1);
        } else {
          sift_up(slot[v]);  // settled nodes never improve (non-negative weights)
        }
      }
    }
  }
}
}  // namespace

Eigen::MatrixXd geodesic_distances(const NeighborGraph& graph) {
  const int n = graph.node_count;
  Eigen::MatrixXd g(n, n);
  // Column-major: source s fills column s contiguously.
  // Sources in chunks, so each task reuses its scratch heap.
  constexpr int kChunk = 32;
  parallel_for((n + kChunk - 1) / kChunk, [&](int c) {
    std::vector<int> heap, slot;
    heap.reserve(n);
    for (int s = c * kChunk; s < std::min(n, (c + 1) * kChunk); ++s)
      dijkstra(graph, s, g.col(s).data(), heap, slot);
  });
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) {
      const double m = std::min(g(i, j), g(j, i));
      g(i, j) = m;
      g(j, i) = m;
    }
    g(j, j) = 0.0;
  }
  return g;
}

}  // namespace manimo
