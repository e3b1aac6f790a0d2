#include "core/embed/geodesic.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <random>
#include <utility>
#include <vector>

#include "core/base/huge_pages.h"
#include "core/base/parallel_for.h"
#include "core/embed/simd_kernels.h"

namespace manimo {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct HeapEntry {
  double key;
  int node;
};

// 4-ary min-heap with lazy deletion: a node may sit in it several times, only the entry
// whose key equals its current tentative distance is live.
struct MinHeap {
  std::vector<HeapEntry> a;

  bool empty() const { return a.empty(); }
  void clear() { a.clear(); }
  void push(HeapEntry e) {
    std::size_t pos = a.size();
    a.push_back(e);
    while (pos > 0) {
      const std::size_t parent = (pos - 1) >> 2;
      if (a[parent].key <= e.key) break;
      a[pos] = a[parent];
      pos = parent;
    }
    a[pos] = e;
  }
  HeapEntry pop() {
    const HeapEntry top = a[0];
    const HeapEntry last = a.back();
    a.pop_back();
    const std::size_t size = a.size();
    if (size == 0) return top;
    std::size_t pos = 0;
    while (true) {
      const std::size_t first = 4 * pos + 1;
      if (first >= size) break;
      std::size_t best = first;
      const std::size_t end = std::min(first + 4, size);
      for (std::size_t c = first + 1; c < end; ++c)
        if (a[c].key < a[best].key) best = c;
      if (a[best].key >= last.key) break;
      a[pos] = a[best];
      pos = best;
    }
    a[pos] = last;
    return top;
  }
};

// A fixed Fisher-Yates shuffle (std::shuffle's algorithm differs between libraries; the
// result must not). Spread-out sources make the known rows surround every later source.
std::vector<int> source_order(int n) {
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::mt19937 rng(20100601u);
  for (int i = n - 1; i > 0; --i)
    std::swap(order[i], order[static_cast<int>(rng() % static_cast<std::uint32_t>(i + 1))]);
  return order;
}

// The graph with node order[p] renamed p, so "rows already known" is an index range.
NeighborGraph renumbered(const NeighborGraph& g, const std::vector<int>& order,
                         const std::vector<int>& position) {
  NeighborGraph r;
  r.node_count = g.node_count;
  r.offsets.assign(1, 0);
  r.targets.reserve(g.targets.size());
  r.weights.reserve(g.weights.size());
  std::vector<std::pair<int, double>> edges;
  for (int p = 0; p < g.node_count; ++p) {
    const int u = order[p];
    edges.clear();
    for (int e = g.offsets[u]; e < g.offsets[u + 1]; ++e)
      edges.push_back({position[g.targets[e]], g.weights[e]});
    std::sort(edges.begin(), edges.end());
    for (const auto& [v, w] : edges) {
      r.targets.push_back(v);
      r.weights.push_back(w);
    }
    r.offsets.push_back(static_cast<int>(r.targets.size()));
  }
  return r;
}

struct Scratch {
  std::vector<double> edge;  // length of the live heap entry; -1 once settled; +inf untouched
  std::vector<int> touched;  // nodes whose `edge` is not +inf
  MinHeap heap;
};

// Distances from source p to the nodes after it, into g(v, p) for v > p. Column p serves as
// the search's distance array (its rows <= p are scratch, overwritten by the mirror later).
// Known rows: nodes below `known_end` and nodes in [own_begin, p); their distances to later
// nodes sit in g(v, u), v > u (the lower triangle).
void distances_after(const NeighborGraph& graph, int p, int known_end, int own_begin,
                     Eigen::MatrixXd& g, Scratch& sc) {
  auto known = [&](int u) { return u < known_end || (u >= own_begin && u < p); };
  const int n = graph.node_count;
  double* dist = g.col(p).data();  // best length known, from edges or from a known row
  std::fill(dist, dist + n, kInf);
  if (static_cast<int>(sc.edge.size()) != n) sc.edge.assign(n, kInf);
  double* edge = sc.edge.data();
  dist[p] = edge[p] = 0.0;
  sc.touched.push_back(p);
  sc.heap.clear();
  sc.heap.push({0.0, p});
  while (!sc.heap.empty()) {
    const HeapEntry top = sc.heap.pop();
    const int u = top.node;
    if (top.key != edge[u]) continue;  // stale or settled
    edge[u] = -1.0;
    const double du = top.key;
    if (known(u)) {
      // d(p, u) is known exactly. Clearly shorter than this path: u lies behind another
      // known node, which has covered everything beyond u. (The 1e-12 margin keeps a path
      // summed in another order from passing for a shorter one.)
      if (g(p, u) < du * (1 - 1e-12)) continue;
      const double* row = g.col(u).data();
      const int from = std::max(known_end, u + 1);
      min_plus_row(dist + from, row + from, du, n - from);
      continue;
    }
    if (dist[u] < du) continue;  // a known row reached u by a shorter path, and all beyond it
    for (int e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
      const int v = graph.targets[e];
      const double nd = du + graph.weights[e];
      if (nd < dist[v]) {
        if (edge[v] == kInf) {
          sc.touched.push_back(v);
          // A known node's d(p, v) sits far off in column v: fetch it while v waits in the
          // heap (a cache miss each otherwise, 14 % of the search at n = 4000).
          if (known(v)) __builtin_prefetch(g.col(v).data() + p);
        }
        dist[v] = edge[v] = nd;
        sc.heap.push({nd, v});
      }
    }
  }
  for (int v : sc.touched) edge[v] = kInf;
  sc.touched.clear();
}

// Which chunks of sources are finished, for chunks that wait on earlier ones. Completion is
// published under the mutex, so a row written by one thread is seen whole by the others.
class ChunkProgress {
 public:
  explicit ChunkProgress(int chunks) : done_(chunks, 0) {}
  // Blocks until chunks [0, end) are all done; false when another thread failed.
  bool wait_for_chunks_below(int end) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return failed_ || prefix_ >= end; });
    return !failed_;
  }
  void finish(int chunk) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_[chunk] = 1;
      while (prefix_ < static_cast<int>(done_.size()) && done_[prefix_]) ++prefix_;
    }
    changed_.notify_all();
  }
  void fail() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      failed_ = true;
    }
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<char> done_;
  int prefix_ = 0;  // chunks [0, prefix_) are done
  bool failed_ = false;
};

// Renames rows and columns back: result(i, j) = g(position[i], position[j]), in place.
void permute_back(Eigen::MatrixXd& g, const std::vector<int>& position) {
  const int n = static_cast<int>(g.rows());
  std::vector<char> moved(n, 0);
  std::vector<double> tmp(n);
  for (int start = 0; start < n; ++start) {  // columns, following the permutation's cycles
    if (moved[start]) continue;
    std::copy(g.col(start).data(), g.col(start).data() + n, tmp.data());
    for (int j = start;;) {
      moved[j] = 1;
      const int from = position[j];
      if (from == start) {
        std::copy(tmp.begin(), tmp.end(), g.col(j).data());
        break;
      }
      std::copy(g.col(from).data(), g.col(from).data() + n, g.col(j).data());
      j = from;
    }
  }
  for (int j = 0; j < n; ++j) {  // then the entries of each column
    double* c = g.col(j).data();
    std::copy(c, c + n, tmp.data());
    for (int i = 0; i < n; ++i) c[i] = tmp[position[i]];
  }
}

}  // namespace

RenumberedGraph breadth_first_renumbered(const NeighborGraph& graph) {
  const int n = graph.node_count;
  RenumberedGraph r;
  r.order.reserve(n);
  r.position.assign(n, -1);
  for (int root = 0; root < n; ++root) {
    if (r.position[root] >= 0) continue;
    r.position[root] = static_cast<int>(r.order.size());
    r.order.push_back(root);
    for (size_t head = r.order.size() - 1; head < r.order.size(); ++head) {
      const int u = r.order[head];
      for (int e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
        const int v = graph.targets[e];
        if (r.position[v] >= 0) continue;
        r.position[v] = static_cast<int>(r.order.size());
        r.order.push_back(v);
      }
    }
  }
  r.graph = renumbered(graph, r.order, r.position);
  return r;
}

Eigen::VectorXd geodesic_row(const NeighborGraph& graph, int source) {
  return geodesic_from_sources(graph, {source}, {0.0});  // one source at distance 0
}

Eigen::VectorXd geodesic_row_reusing(const NeighborGraph& graph, int source,
                                     const std::vector<const double*>& known_row) {
  const int n = graph.node_count;
  Eigen::VectorXd out = Eigen::VectorXd::Constant(n, kInf);
  std::vector<double> edge(n, kInf);  // length of the live heap entry; -1 once settled
  double* dist = out.data();
  MinHeap heap;
  dist[source] = edge[source] = 0.0;
  heap.push({0.0, source});
  while (!heap.empty()) {
    const HeapEntry top = heap.pop();
    const int u = top.node;
    if (top.key != edge[u]) continue;  // stale or settled
    edge[u] = -1.0;
    const double du = top.key;
    if (const double* row = known_row[u]) {
      // Clearly shorter than this path: u lies behind another known node, which has
      // covered everything beyond u (as in distances_after).
      if (row[source] < du * (1 - 1e-12)) continue;
      min_plus_row(dist, row, du, n);
      continue;
    }
    if (dist[u] < du) continue;  // a known row reached u by a shorter path, and all beyond it
    for (int e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
      const int v = graph.targets[e];
      const double nd = du + graph.weights[e];
      if (nd < dist[v]) {
        dist[v] = edge[v] = nd;
        heap.push({nd, v});
      }
    }
  }
  return out;
}

Eigen::VectorXd geodesic_from_sources(const NeighborGraph& graph, const std::vector<int>& sources,
                                      const std::vector<double>& start) {
  const int n = graph.node_count;
  Eigen::VectorXd dist = Eigen::VectorXd::Constant(n, kInf);
  MinHeap heap;
  for (size_t i = 0; i < sources.size() && i < start.size(); ++i)
    if (start[i] < dist[sources[i]]) {
      dist[sources[i]] = start[i];
      heap.push({start[i], sources[i]});
    }
  while (!heap.empty()) {
    const HeapEntry top = heap.pop();
    const int u = top.node;
    if (top.key != dist[u]) continue;
    for (int e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
      const int v = graph.targets[e];
      const double nd = top.key + graph.weights[e];
      if (nd < dist[v]) {
        dist[v] = nd;
        heap.push({nd, v});
      }
    }
  }
  return dist;
}

Eigen::MatrixXd geodesic_distances(const NeighborGraph& graph, CancelFlag cancel) {
  return geodesic_distances(graph, Eigen::MatrixXd(), cancel);
}

Eigen::MatrixXd geodesic_distances(const NeighborGraph& graph, Eigen::MatrixXd&& storage,
                                   CancelFlag cancel) {
  const int n = graph.node_count;
  const std::vector<int> order = source_order(n);
  std::vector<int> position(n);
  for (int p = 0; p < n; ++p) position[order[p]] = p;
  const NeighborGraph g = renumbered(graph, order, position);

  Eigen::MatrixXd d = std::move(storage);
  if (d.size() == Eigen::Index{n} * n) {
    d.resize(n, n);  // the same storage: every entry is written below
  } else {
    d = Eigen::MatrixXd();
    d.resize(n, n);
    advise_huge_pages(d.data(), sizeof(double) * d.size());
  }
  // Chunks of kChunk sources, each run by one thread in order: a source reuses the rows of
  // the sources before it in its chunk and of every chunk more than kLag chunks back, never
  // of the kLag chunks just before its own, which may still be running on other threads. So
  // what a source reuses depends on its index alone, never on the threads; a chunk waits
  // only when a chunk it needs is still running (kLag + 1 threads run without waiting).
  constexpr int kChunk = 8, kLag = 3;
  constexpr int kThreadedGeodesicsFrom = 256;  // points; below, a thread start costs more
  const int chunks = (n + kChunk - 1) / kChunk;
  ChunkProgress progress(chunks);
  std::atomic<int> next{0};
  const int threads = n >= kThreadedGeodesicsFrom ? default_thread_count() : 1;
  parallel_for(
      threads,
      [&](int) {
        Scratch sc;
        for (int c = next.fetch_add(1); c < chunks; c = next.fetch_add(1)) {
          const int known_end = std::max(0, c - kLag) * kChunk;
          if (!progress.wait_for_chunks_below(c - kLag)) return;
          const int begin = c * kChunk, end = std::min(n, begin + kChunk);
          try {
            for (int p = begin; p < end && !cancel_requested(cancel); ++p)
              distances_after(g, p, known_end, begin, d, sc);
          } catch (...) {
            progress.fail();  // no thread waits for this chunk forever
            throw;
          }
          progress.finish(c);
        }
      },
      threads);
  if (cancel_requested(cancel)) return d;
  constexpr int kTile = 64;  // mirror the lower triangle, tile by tile for the cache
  for (int jb = 0; jb < n; jb += kTile)
    for (int ib = jb; ib < n; ib += kTile)
      for (int j = jb; j < std::min(n, jb + kTile); ++j)
        for (int i = std::max(ib, j + 1); i < std::min(n, ib + kTile); ++i) d(j, i) = d(i, j);
  d.diagonal().setZero();
  permute_back(d, position);
  return d;
}

}  // namespace manimo
