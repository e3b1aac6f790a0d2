#include "core/control/projection_refine.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/space/sample_replay.h"

namespace manimo {

namespace {

struct Search {
  std::function<Result<SynthesisResult>(const Eigen::VectorXd&)> synthesize_at;
  const FeatureBasis* basis;
  const Eigen::VectorXd* target;
  int evaluations = 0;
  std::string error{};  // the first synthesis error met, if any

  // Squared feature distance of synthesis at `p` to the clip (infinity where it fails).
  double cost(const Eigen::VectorXd& p) {
    ++evaluations;
    auto r = synthesize_at(p);
    if (!r) {
      if (error.empty()) error = r.error();
      return std::numeric_limits<double>::infinity();
    }
    return (motion_feature(r->motion, *basis) - *target).squaredNorm();
  }
};

double nlopt_cost(unsigned n, const double* x, double* /*grad*/, void* data) {
  return static_cast<Search*>(data)->cost(Eigen::Map<const Eigen::VectorXd>(x, n));
}

Result<RefinedPoint> refine(const Space& space, Search search, const Eigen::VectorXd& start,
                            int max_evaluations) {
  if (space.sample_count() == 0) return Error{"the space has no samples"};
  if (start.size() != space.dims())
    return Error{"the point has " + std::to_string(start.size()) +
                 " coordinates but the space has " + std::to_string(space.dims()) + " dimensions"};
  const Eigen::VectorXd lo = space.coords.colwise().minCoeff().transpose();
  const Eigen::VectorXd hi = space.coords.colwise().maxCoeff().transpose();
  RefinedPoint out;
  out.coordinates = start.cwiseMax(lo).cwiseMin(hi);
  const double before = search.cost(out.coordinates);
  if (!search.error.empty()) return Error{search.error};
  out.distance_before = out.distance_after = std::sqrt(before);
  const Eigen::Index d = start.size();
  // Steps of 3 % of the space's extent: the ISOMAP point is near, and a small simplex
  // keeps the search in its basin (a larger one finds the same points in more syntheses).
  Eigen::VectorXd step = (0.03 * (hi - lo)).cwiseMax(1e-9);
  Eigen::VectorXd x = out.coordinates;
  nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, static_cast<unsigned>(d));
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, nlopt_cost, &search);
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_maxeval(opt, std::max(1, max_evaluations - 1));
  nlopt_set_xtol_abs1(opt, 1e-6 * std::max((hi - lo).maxCoeff(), 1e-9));
  double best = before;
  const nlopt_result done = nlopt_optimize(opt, x.data(), &best);
  nlopt_destroy(opt);
  out.evaluations = search.evaluations;
  // A failed or worse search leaves the start point (Nelder-Mead returns its best vertex).
  if (done > 0 && best < before && x.allFinite()) {
    out.coordinates = x;
    out.distance_after = std::sqrt(best);
  }
  return out;
}

}  // namespace

Result<RefinedPoint> refine_projected_point(Space& space, const FeatureBasis& basis,
                                            const Eigen::VectorXd& clip_feature,
                                            const Eigen::VectorXd& start,
                                            const SynthesisOptions& options, int max_evaluations) {
  Search search{[&](const Eigen::VectorXd& p) { return synthesize_replaying(space, p, options); },
                &basis, &clip_feature};
  return refine(space, std::move(search), start, max_evaluations);
}

Result<RefinedPoint> refine_projected_point(const Space& space, const FeatureBasis& basis,
                                            const Eigen::VectorXd& clip_feature,
                                            const Eigen::VectorXd& start,
                                            const SynthesisOptions& options, int max_evaluations) {
  const auto waiting = std::count(space.pending.begin(), space.pending.end(), true);
  if (waiting > 0)
    return Error{"refining a projection needs the space's samples made (" +
                 std::to_string(waiting) + " pending)"};
  Search search{[&](const Eigen::VectorXd& p) { return synthesize(space, p, options); }, &basis,
                &clip_feature};
  return refine(space, std::move(search), start, max_evaluations);
}

}  // namespace manimo
