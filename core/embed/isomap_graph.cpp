#include "core/embed/isomap_graph.h"

#include <algorithm>

#include "core/base/number_text.h"

namespace manimo {

Result<IsomapGraph> isomap_graph(int n, const IsomapOptions& options,
                                 const std::function<NeighborGraph(int k)>& knn,
                                 const std::function<NeighborGraph()>& epsilon_ball) {
  IsomapGraph r;
  if (options.epsilon > 0) {
    r.graph = epsilon_ball();
    if (cancel_requested(options.cancel)) return Error{kCancelledError};
    r.epsilon_used = options.epsilon;
    r.components_at_start = connected_components(r.graph);
    if (r.components_at_start > 1)
      return Error{"ISOMAP: the epsilon graph (epsilon " + number_text(options.epsilon) + ") has " +
                   std::to_string(r.components_at_start) +
                   " connected components; use a larger epsilon or --neighbors"};
    return r;
  }
  const int requested =
      options.neighbors > 0 ? std::min(options.neighbors, n - 1) : default_neighbor_count(n);
  if (options.neighbors == 0)
    r.notes.push_back("k = " + std::to_string(requested) + " neighbours (default for " +
                      std::to_string(n) + " samples)");
  else if (options.neighbors > n - 1)
    r.notes.push_back("k = " + std::to_string(options.neighbors) + " exceeds " + std::to_string(n) +
                      " - 1 other samples; using k = " + std::to_string(requested));
  int k = requested;
  r.graph = knn(k);
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  r.components_at_start = connected_components(r.graph);
  if (r.components_at_start > 1) {
    if (!options.raise_k_until_connected)
      return Error{"ISOMAP: the " + std::to_string(k) + "-nearest-neighbour graph has " +
                   std::to_string(r.components_at_start) + " connected components; use a larger k"};
    // Connectivity only grows with k: double until connected (k = n - 1 always is), then
    // bisect for the smallest connecting k, so a badly split set costs O(log n) graphs.
    int bad = k, good = k;
    while (good < n - 1) {
      good = std::min(n - 1, 2 * good);
      if (connected_components(knn(good)) == 1) break;
      bad = good;
    }
    while (good - bad > 1) {
      const int mid = (bad + good) / 2;
      if (connected_components(knn(mid)) == 1)
        good = mid;
      else
        bad = mid;
    }
    if (cancel_requested(options.cancel)) return Error{kCancelledError};
    k = good;
    r.graph = knn(k);
    r.notes.push_back("graph had " + std::to_string(r.components_at_start) + " components at k=" +
                      std::to_string(requested) + "; raised k to " + std::to_string(k));
  }
  r.neighbors_used = k;
  return r;
}

void record_graph_choice(const IsomapGraph& chosen, IsomapResult& r) {
  r.neighbors_used = chosen.neighbors_used;
  r.epsilon_used = chosen.epsilon_used;
  r.components_at_start = chosen.components_at_start;
  r.notes = chosen.notes;
}

}  // namespace manimo
