#include "core/space/resample.h"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nanoflann.hpp>
#include <random>
#include <string>
#include <unordered_map>

#include "core/base/number_text.h"
#include "core/base/parallel_for.h"
#include "core/embed/nearest_neighbors.h"
#include "core/motion/motion_blend.h"
#include "core/space/effector_blend.h"

namespace manimo {

Status validate_resample(const ResampleOptions& o, int samples, int dims) {
  if (!(o.lambda >= kMinLambda && o.lambda <= kMaxLambda))
    return Error{"lambda must be between 0.5 and 3 (got " + number_text(o.lambda) + ")"};
  if (dims < 1) return Error{"resampling needs at least 1 dimension"};
  if (dims > kMaxResampleDims)
    return Error{"resampling supports at most " + std::to_string(kMaxResampleDims) +
                 " dimensions (got " + std::to_string(dims) + ")"};
  if (samples < dims + 1)
    return Error{"resampling in " + std::to_string(dims) + " dimensions needs at least " +
                 std::to_string(dims + 1) + " samples (got " + std::to_string(samples) + ")"};
  // The dense set is re-embedded with ISOMAP, whose distance matrices take n^2 doubles
  // each: 10000 samples already need about 2.4 GB.
  if (o.target_samples > kMaxDenseSamples)
    return Error{"at most " + std::to_string(kMaxDenseSamples) +
                 " samples: re-embedding the dense set needs n^2 memory (got " +
                 std::to_string(o.target_samples) + ")"};
  if (!(o.time_limit_s >= 0.0)) return Error{"the time limit must not be negative"};
  return ok_status();
}

namespace {
// The growing point set as nanoflann sees it (row-major, `count` points of `dims`).
struct PointCloud {
  const std::vector<double>* points = nullptr;
  int dims = 0;
  size_t count = 0;
  size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(size_t i, size_t c) const { return (*points)[i * dims + c]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using DynamicTree =
    nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
                                               PointCloud, -1, size_t>;
using StartTree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd>;

// True when the rows `simplex` of `points` are affinely independent and no other row lies
// strictly inside their circumsphere: a simplex of the Delaunay triangulation of `points`.
// The circumcentre c solves 2 (x_k - x_0) . c = |x_k|^2 - |x_0|^2 for k = 1..d; a row
// inside the sphere would be nearer to c than the vertices, so it is among c's d+2 nearest.
bool is_delaunay_simplex(const Eigen::MatrixXd& points, const StartTree& tree,
                         const std::vector<int>& simplex) {
  const int d = static_cast<int>(points.cols()), n = static_cast<int>(points.rows());
  const Eigen::RowVectorXd x0 = points.row(simplex[0]);
  Eigen::MatrixXd a(d, d);
  Eigen::VectorXd b(d);
  for (int k = 1; k <= d; ++k) {
    const Eigen::RowVectorXd xk = points.row(simplex[k]);
    a.row(k - 1) = 2.0 * (xk - x0);
    b[k - 1] = xk.squaredNorm() - x0.squaredNorm();
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (lu.rank() < d) return false;  // flat simplex: it spans no d-dimensional region
  const Eigen::VectorXd c = lu.solve(b);
  const double r2 = (c.transpose() - x0).squaredNorm();
  const int count = std::min(n, d + 2);
  Eigen::Index index[kMaxResampleDims + 2];
  double dist_sq[kMaxResampleDims + 2];
  tree.query(c.data(), static_cast<size_t>(count), index, dist_sq);
  for (int i = 0; i < count; ++i) {
    if (std::find(simplex.begin(), simplex.end(), static_cast<int>(index[i])) != simplex.end())
      continue;
    // Relative slack: points on the sphere (co-circular samples) do not count as inside.
    if (dist_sq[i] < r2 * (1.0 - 1e-9)) return false;
  }
  return true;
}

}  // namespace

double mean_nearest_spacing(const Eigen::MatrixXd& coords) {
  const std::vector<double> d = nearest_neighbor_distances(coords);
  if (d.empty()) return 0.0;
  double total = 0.0;
  for (double v : d) total += v;
  return total / static_cast<double>(d.size());
}

double reachable_volume(const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(c.rows()), d = static_cast<int>(c.cols());
  if (n == 0) return 0.0;
  if (d == 1) return c.maxCoeff() - c.minCoeff();
  if (d >= 3) {
    // Monte Carlo over the bounding box against an outer approximation of the hull: the
    // intersection of the samples' supporting slabs along 128 fixed random directions.
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int directions = 128, tries = 20000;
    Eigen::MatrixXd dir(directions, d);
    for (int i = 0; i < directions; ++i) {
      for (int k = 0; k < d; ++k) dir(i, k) = g(rng);
      dir.row(i).normalize();
    }
    const Eigen::MatrixXd proj = c * dir.transpose();  // n x directions
    const Eigen::RowVectorXd hi = proj.colwise().maxCoeff(), lo = proj.colwise().minCoeff();
    const Eigen::RowVectorXd bmin = c.colwise().minCoeff(), bmax = c.colwise().maxCoeff();
    int inside = 0;
    Eigen::RowVectorXd x(d);
    for (int t = 0; t < tries; ++t) {
      for (int k = 0; k < d; ++k) x[k] = bmin[k] + (bmax[k] - bmin[k]) * u(rng);
      const Eigen::RowVectorXd px = x * dir.transpose();
      inside += ((px.array() <= hi.array()) && (px.array() >= lo.array())).all() ? 1 : 0;
    }
    return (bmax - bmin).prod() * inside / tries;
  }
  // Andrew's monotone chain, then the shoelace formula.
  std::vector<Eigen::Vector2d> p(n);
  for (int i = 0; i < n; ++i) p[i] = c.row(i).transpose();
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * n);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (int i = n - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  double area = 0.0;
  for (int i = 0; i + 1 < k; ++i)
    area += hull[i].x() * hull[i + 1].y() - hull[i + 1].x() * hull[i].y();
  return std::abs(area) / 2.0;
}

double uniform_nearest_spacing(double volume, int samples, int dims) {
  const double pi = 3.14159265358979323846;
  const double ball = std::pow(pi, dims / 2.0) / std::tgamma(dims / 2.0 + 1.0);
  return std::tgamma(1.0 + 1.0 / dims) / std::pow(ball * samples / volume, 1.0 / dims);
}

Result<ResampleStats> dense_resample(Eigen::MatrixXd& coords, std::vector<Motion>& samples,
                                     std::vector<SampleRecipe>& recipes, const BodyRoot& body_root,
                                     const ResampleOptions& o, const ProgressFn& progress,
                                     const std::atomic<bool>* cancel) {
  const int d = static_cast<int>(coords.cols());
  const int n0 = static_cast<int>(coords.rows());
  if (auto s = validate_resample(o, n0, d); !s) return Error{s.error()};
  const bool with_motions = !samples.empty();
  if (with_motions && samples.size() != static_cast<size_t>(n0))
    return Error{"resampling needs one motion per sample"};
  ResampleStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  const int target = std::max(o.target_samples, n0);
  if (target == n0) {
    stats.reached_target = true;
    return stats;
  }
  const double volume = reachable_volume(coords);
  if (!(volume > 0.0))
    return Error{"the samples span no " + std::to_string(d) +
                 "-dimensional region (all on a lower-dimensional set); cannot resample"};
  stats.initial_threshold = stats.threshold = o.lambda * uniform_nearest_spacing(volume, target, d);
  double tau2 = stats.threshold * stats.threshold;

  // Flat row-major copy of the points: the inner loops run over it.
  std::vector<double> pts(static_cast<size_t>(target) * d);
  for (int i = 0; i < n0; ++i)
    for (int c = 0; c < d; ++c) pts[static_cast<size_t>(i) * d + c] = coords(i, c);
  Eigen::VectorXd lo = coords.colwise().minCoeff().transpose(),
                  hi = coords.colwise().maxCoeff().transpose();

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::exponential_distribution<double> expo(1.0);
  const int m = d + 1;
  std::vector<int> nn(m);
  std::vector<double> nd(m), w(m), p(d), y(d);
  std::vector<Eigen::Index> nn_index(m);
  const int starts = o.start_samples > 0 ? std::min(o.start_samples, n0) : n0;
  if (starts < m)
    return Error{"resampling needs at least " + std::to_string(m) + " starting samples"};
  const Eigen::MatrixXd start = coords.topRows(starts);
  const StartTree start_tree(static_cast<size_t>(d), std::cref(start), 10);
  PointCloud cloud{&pts, d, static_cast<size_t>(n0)};
  DynamicTree tree(d, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10),
                   static_cast<size_t>(target));
  // The test of a simplex, once per simplex: the candidates land in the same few hundred
  // simplices of the starting samples again and again (430,000 candidates for the 2000-sample
  // walk space). Keyed by the ordered vertices (the test's rounding depends on their order).
  std::unordered_map<std::uint64_t, bool> known_simplices;
  const bool keyed = m <= 4 && starts <= 0xFFFF;
  auto delaunay = [&](const std::vector<int>& simplex) {
    if (!keyed) return is_delaunay_simplex(start, start_tree, simplex);
    std::uint64_t key = 0;
    for (int v : simplex) key = key << 16 | static_cast<std::uint64_t>(v);
    const auto [at, inserted] = known_simplices.try_emplace(key, false);
    if (inserted) at->second = is_delaunay_simplex(start, start_tree, simplex);
    return at->second;
  };
  samples.reserve(target);
  int n = n0;
  long idle = 0;
  while (n < target) {
    if ((stats.candidates & 255) == 0) {
      if (cancel && cancel->load()) {
        stats.cancelled = true;
        break;
      }
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (elapsed > o.time_limit_s) {
        stats.hit_time_limit = true;
        break;
      }
    }
    if (idle >= o.max_idle_tries) {
      stats.stalled = true;
      break;
    }
    if (idle > 0 && o.patience > 0 && idle % o.patience == 0) {
      stats.threshold *= 0.9;
      tau2 = stats.threshold * stats.threshold;
      ++stats.shrinks;
    }
    ++stats.candidates;
    ++idle;
    for (int c = 0; c < d; ++c) p[c] = lo[c] + (hi[c] - lo[c]) * unit(rng);
    // The d+1 nearest of the samples the pass started from, if they span a Delaunay
    // simplex of them (see the header).
    start_tree.query(p.data(), static_cast<size_t>(m), nn_index.data(), nd.data());
    for (int k = 0; k < m; ++k) nn[k] = static_cast<int>(nn_index[k]);
    if (!delaunay(nn)) continue;
    double total = 0.0;
    for (int k = 0; k < m; ++k) total += (w[k] = expo(rng));
    for (int k = 0; k < m; ++k) w[k] /= total;
    std::fill(y.begin(), y.end(), 0.0);
    for (int k = 0; k < m; ++k)
      for (int c = 0; c < d; ++c) y[c] += w[k] * pts[static_cast<size_t>(nn[k]) * d + c];
    // Eq. (3): the nearest existing sample must be at least tau away.
    bool far_enough;
    {
      size_t nearest = 0;
      double d2 = 0.0;
      nanoflann::KNNResultSet<double, size_t, size_t> result(1);
      result.init(&nearest, &d2);
      tree.findNeighbors(result, y.data(), nanoflann::SearchParams());
      far_enough = d2 >= tau2;
    }
    if (!far_enough) continue;
    idle = 0;
    for (int c = 0; c < d; ++c) pts[static_cast<size_t>(n) * d + c] = y[c];
    cloud.count = static_cast<size_t>(n) + 1;
    tree.addPoints(static_cast<size_t>(n), static_cast<size_t>(n));
    SampleRecipe r;
    r.sources.assign(nn.begin(), nn.end());
    r.weights.assign(w.begin(), w.end());
    recipes.push_back(std::move(r));
    ++n;
    ++stats.accepted;
    if (progress && (stats.accepted % 64 == 0 || n == target))
      progress(static_cast<double>(n - n0) / (target - n0), "dense resampling");
  }
  // The motions, blended after the draw and in parallel: a recipe's sources are all samples
  // the pass started from, so no new sample depends on another.
  if (with_motions && n > n0) {
    const size_t first_recipe = recipes.size() - static_cast<size_t>(n - n0);
    samples.resize(static_cast<size_t>(n));
    // The starting samples' effector trajectories, once each (none without a kept effector).
    std::vector<EffectorTrack> tracks(o.effector.enabled() ? static_cast<size_t>(starts) : 0);
    parallel_for(static_cast<int>(tracks.size()),
                 [&](int i) { tracks[i] = effector_track(samples[i], o.effector); });
    parallel_for(n - n0, [&](int i) {
      if (cancel && cancel->load()) return;
      const SampleRecipe& r = recipes[first_recipe + static_cast<size_t>(i)];
      std::vector<const Motion*> from(r.sources.size());
      std::vector<const EffectorTrack*> from_tracks;
      for (size_t k = 0; k < from.size(); ++k) {
        from[k] = &samples[r.sources[k]];
        if (!tracks.empty()) from_tracks.push_back(&tracks[r.sources[k]]);
      }
      blend_keeping_effector(from, r.weights, body_root, o.effector, from_tracks,
                             samples[static_cast<size_t>(n0 + i)]);
    });
    if (cancel && cancel->load()) stats.cancelled = true;
  }
  stats.reached_target = n == target;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  coords.conservativeResize(n, d);
  for (int i = n0; i < n; ++i)
    for (int c = 0; c < d; ++c) coords(i, c) = pts[static_cast<size_t>(i) * d + c];
  return stats;
}

}  // namespace manimo
