// The plot's per-space data (editor_influence_radii): influence radii of the editor's 10,000-point
// benchmark space through the k-d tree against the pairwise scan the panel used to run on opening.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>

#include "influence_reference.h"
#include "ui/actions/editor_actions.h"
#include "ui/panels/editor.h"

using namespace manimo;
using namespace manimo::ui;

namespace {
template <class F>
double median_seconds(int runs, F&& f) {
  std::vector<double> s;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(s.begin(), s.end());
  return s[s.size() / 2];
}
}  // namespace

TEST_CASE("influence radii of a 10,000-point space equal the pairwise scan (timed, not asserted)") {
  LoadedSpace loaded;
  loaded.view = make_benchmark_space(10000);
  const SpaceView& space = loaded.view;
  std::vector<std::pair<double, double>> xy;
  for (const PlotPoint& p : space.points) xy.push_back({p.x, p.y});
  std::vector<double> want, got;
  const double brute_s = median_seconds(3, [&] { want = test::influence_radii_brute_force(xy); });
  const double tree_s = median_seconds(5, [&] {
    loaded.influence_radius.clear();  // recompute, not the cached copy
    got = editor_influence_radii(loaded);
  });
  REQUIRE(got.size() == 10000);
  CHECK(test::count_different(got, want) == 0);
  CHECK(*std::min_element(got.begin(), got.end()) > 0);  // random normal points: no duplicates
  MESSAGE("influence radii, 10000 points: pairwise scan " << brute_s * 1e3 << " ms, k-d tree "
                                                          << tree_s * 1e3 << " ms (median)");
}
