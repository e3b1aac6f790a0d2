#include "core/embed/isomap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <utility>

#include "core/base/number_text.h"
#include "core/base/parallel_for.h"
#include "core/embed/geodesic.h"
#include "core/embed/isomap_graph.h"
#include "core/embed/mds.h"
#include "core/embed/neighbor_graph.h"

namespace manimo {

namespace {

// One-line description of what is wrong with the matrix, or "".
std::string check_distances(const Eigen::MatrixXd& d) {
  const Eigen::Index n = d.rows();
  if (d.cols() != n)
    return "ISOMAP needs a square distance matrix, got " + std::to_string(n) + " x " +
           std::to_string(d.cols());
  constexpr Eigen::Index kTile = 64;  // the lower triangle against the upper, tile by tile
  for (Eigen::Index jb = 0; jb < n; jb += kTile)
    for (Eigen::Index ib = jb; ib < n; ib += kTile)
      for (Eigen::Index j = jb; j < std::min(n, jb + kTile); ++j)
        for (Eigen::Index i = std::max(ib, j); i < std::min(n, ib + kTile); ++i) {
          const double v = d(i, j);
          auto at = [&] { return "(" + std::to_string(i) + ", " + std::to_string(j) + ")"; };
          if (!std::isfinite(v)) return "ISOMAP: distance " + at() + " is not finite";
          if (v < 0) return "ISOMAP: distance " + at() + " is negative (" + number_text(v) + ")";
          if (!std::isfinite(d(j, i)))
            return "ISOMAP: distance (" + std::to_string(j) + ", " + std::to_string(i) +
                   ") is not finite";
          if (i == j && v != 0) return "ISOMAP: distance " + at() + " on the diagonal is not zero";
          if (std::abs(v - d(j, i)) > 1e-9 * std::max(1.0, std::abs(v)))
            return "ISOMAP: the distance matrix is not symmetric at " + at();
        }
  return "";
}
}  // namespace

std::vector<double> residual_variances(const Eigen::MatrixXd& geodesic,
                                       const Eigen::MatrixXd& coords) {
  const Eigen::Index n = geodesic.rows();
  const int dims = static_cast<int>(coords.cols());
  std::vector<double> out(dims, 1.0);
  if (n < 3 || dims == 0) return out;
  // Pearson correlation accumulated in one pass over the pairs i > j, column by column, each
  // column's sums vectorised; shifted by the first pair (1, 0) for stability. The distance in
  // the first d coordinates grows from the first d - 1. Eight fixed pieces of the columns (equal
  // numbers of pairs), handed to the threads as they come free, are summed separately and
  // added in a fixed order, so the result does not depend on the threads.
  struct Sums {
    double sx = 0, sxx = 0;
    std::vector<double> sy, syy, sxy;
  };
  const double x0 = geodesic(1, 0);
  Eigen::ArrayXd y0(dims);
  {
    double sq = 0;
    for (int k = 0; k < dims; ++k) {
      const double diff = coords(1, k) - coords(0, k);
      sq += diff * diff;
      y0[k] = std::sqrt(sq);
    }
  }
  // Columns [0, j) hold a share 1 - (1 - j / n)^2 of the pairs.
  constexpr int kPieces = 8;
  auto bound = [&](int k) {
    return static_cast<Eigen::Index>(std::lround(
        static_cast<double>(n) * (1.0 - std::sqrt(1.0 - static_cast<double>(k) / kPieces))));
  };
  Sums sums[kPieces];
  constexpr Eigen::Index kThreadedFrom = 512;  // points; below, a thread start costs more
  parallel_for(
      kPieces,
      [&](int piece) {
        Sums& s = sums[piece];
        s.sy.assign(dims, 0.0);
        s.syy.assign(dims, 0.0);
        s.sxy.assign(dims, 0.0);
        Eigen::ArrayXd sq_buf(n), x_buf(n), y_buf(n);
        const Eigen::Index begin = bound(piece), end = bound(piece + 1);
        for (Eigen::Index j = begin; j < end; ++j) {
          const Eigen::Index m = n - 1 - j;
          if (m == 0) continue;
          auto x = x_buf.head(m);
          auto sq = sq_buf.head(m);
          auto y = y_buf.head(m);
          x = geodesic.col(j).tail(m).array() - x0;
          s.sx += x.sum();
          s.sxx += x.square().sum();
          for (int k = 0; k < dims; ++k) {
            const auto diff = coords.col(k).tail(m).array() - coords(j, k);
            if (k == 0) {
              sq = diff.square();
              y = diff.abs() - y0[k];
            } else {
              sq += diff.square();
              y = sq.sqrt() - y0[k];
            }
            s.sy[k] += y.sum();
            s.syy[k] += y.square().sum();
            s.sxy[k] += (x * y).sum();
          }
        }
      },
      n >= kThreadedFrom ? default_thread_count() : 1);
  const double c = static_cast<double>(n) * static_cast<double>(n - 1) / 2;
  double sx = 0, sxx = 0;
  for (const Sums& s : sums) {
    sx += s.sx;
    sxx += s.sxx;
  }
  for (int k = 0; k < dims; ++k) {
    double sy = 0, syy = 0, sxy = 0;
    for (const Sums& s : sums) {
      sy += s.sy[k];
      syy += s.syy[k];
      sxy += s.sxy[k];
    }
    const double vx = sxx - sx * sx / c, vy = syy - sy * sy / c, cov = sxy - sx * sy / c;
    if (!(vx > 0) || !(vy > 0)) continue;
    out[k] = 1.0 - std::min(1.0, cov * cov / (vx * vy));
  }
  return out;
}

double residual_variance(const Eigen::MatrixXd& geodesic, const Eigen::MatrixXd& coords) {
  if (coords.cols() == 0) return 1.0;
  return residual_variances(geodesic, coords).back();
}

namespace {
// Wall and process CPU clocks read together, for the stage timings.
struct StageClock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = process_cpu_s();
  static double process_cpu_s() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  // Seconds since the last call (or construction), wall and CPU.
  void lap(double& wall_s, double& cpu_s) {
    const auto now = std::chrono::steady_clock::now();
    const double c = process_cpu_s();
    wall_s = std::chrono::duration<double>(now - wall).count();
    cpu_s = c - cpu;
    wall = now;
    cpu = c;
  }
};
}  // namespace

Status check_isomap_options(int n, const IsomapOptions& options) {
  if (options.dims < 1)
    return Error{"ISOMAP needs at least 1 dimension, got " + std::to_string(options.dims)};
  const int min_n = std::max(3, options.dims + 1);
  if (n < min_n)
    return Error{"ISOMAP in " + std::to_string(options.dims) + " dimensions needs at least " +
                 std::to_string(min_n) + " clips, got " + std::to_string(n)};
  if (options.neighbors < 0)
    return Error{"ISOMAP: the neighbour count must be positive, got " +
                 std::to_string(options.neighbors)};
  if (options.epsilon < 0 || !std::isfinite(options.epsilon))
    return Error{"ISOMAP: epsilon must be a positive distance, got " +
                 number_text(options.epsilon)};
  return ok_status();
}

namespace {
// `reuse`: when set, it is `distances` itself, whose storage becomes the geodesic matrix.
Result<IsomapResult> run_isomap(const Eigen::MatrixXd& distances, const IsomapOptions& options,
                                Eigen::MatrixXd* reuse) {
  const int n = static_cast<int>(distances.rows());
  if (Status valid = check_isomap_options(n, options); !valid) return Error{valid.error()};
  StageClock clock;
  IsomapTimings timings;
  if (const std::string e = check_distances(distances); !e.empty()) return Error{e};
  if (distances.maxCoeff() <= 0)
    return Error{"ISOMAP: all " + std::to_string(n) +
                 " clips have identical features; nothing to embed"};

  clock.lap(timings.check_s, timings.check_cpu_s);
  auto chosen = isomap_graph(
      n, options, [&](int k) { return knn_graph(distances, k); },
      [&] { return epsilon_graph(distances, options.epsilon); });
  if (!chosen) return Error{chosen.error()};

  clock.lap(timings.graph_s, timings.graph_cpu_s);
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  // (`distances` is not read after this point: with `reuse` it is gone.)
  auto r = reuse ? isomap_of_graph(*chosen, options, std::move(*reuse))
                 : isomap_of_graph(*chosen, options);
  if (!r) return r;
  r->timings.check_s = timings.check_s;
  r->timings.check_cpu_s = timings.check_cpu_s;
  r->timings.graph_s = timings.graph_s;
  r->timings.graph_cpu_s = timings.graph_cpu_s;
  return r;
}
}  // namespace

Result<IsomapResult> isomap_of_graph(const IsomapGraph& chosen, const IsomapOptions& options,
                                     Eigen::MatrixXd&& storage) {
  StageClock clock;
  IsomapTimings timings;
  IsomapResult r;
  record_graph_choice(chosen, r);
  const NeighborGraph& graph = chosen.graph;
  const int n = graph.node_count;
  r.geodesic = geodesic_distances(graph, std::move(storage), options.cancel);
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  clock.lap(timings.geodesic_s, timings.geodesic_cpu_s);
  auto mds = classical_mds(r.geodesic, options.dims, 5);
  if (!mds) return Error{"ISOMAP: " + mds.error()};
  r.coords = mds->coords;
  r.eigenvalues.assign(mds->eigenvalues.data(), mds->eigenvalues.data() + mds->eigenvalues.size());
  for (int k = 0; k < options.dims; ++k)
    if (!(r.eigenvalues[k] > 0))
      r.notes.push_back("eigenvalue " + std::to_string(k + 1) + " is " +
                        number_text(r.eigenvalues[k]) + " (not positive): coordinate " +
                        std::to_string(k + 1) + " is zero");

  const int max_d = std::min(5, static_cast<int>(mds->eigenvalues.size()));
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  Eigen::MatrixXd y(n, max_d);
  for (int k = 0; k < max_d; ++k)
    y.col(k) = std::sqrt(std::max(mds->eigenvalues[k], 0.0)) * mds->eigenvectors.col(k);
  r.residual_variance = residual_variances(r.geodesic, y);
  clock.lap(timings.mds_s, timings.mds_cpu_s);
  r.timings = timings;
  return r;
}

Result<IsomapResult> isomap(const Eigen::MatrixXd& distances, const IsomapOptions& options) {
  return run_isomap(distances, options, nullptr);
}

Result<IsomapResult> isomap(Eigen::MatrixXd&& distances, const IsomapOptions& options) {
  return run_isomap(distances, options, &distances);
}

}  // namespace manimo
