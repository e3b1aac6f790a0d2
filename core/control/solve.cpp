#include "core/control/solve.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/space/synthesis.h"

namespace manimo {

namespace {

// The objective the local search minimises, with the synthesis buffers it reuses.
struct Objective {
  const Space* space;
  const SpaceQuantities* quantities;
  const std::vector<QuantityTarget>* targets;
  QuantityOptions measure;
  SynthesisOptions synthesis;
  int evaluations = 0;
  double best_cost = INFINITY;
  Eigen::VectorXd best_point;

  double at(const Eigen::VectorXd& p) {
    ++evaluations;
    Result<SynthesisResult> r = synthesize(*space, p, synthesis);
    if (!r) return INFINITY;
    const MotionQuantities q = measure_quantities(r->motion, quantities->joints, measure);
    const double c = target_cost(*targets, q);
    if (c < best_cost) best_cost = c, best_point = p;
    return c;
  }
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free
  return static_cast<Objective*>(data)->at(
      Eigen::Map<const Eigen::VectorXd>(x, static_cast<Eigen::Index>(n)));
}

// The best-scoring samples, each at least `separation` from the ones chosen before it, so
// that several starts explore different basins.
std::vector<int> separated_starts(const Eigen::MatrixXd& coords, const std::vector<double>& cost,
                                  int count, double separation) {
  std::vector<int> order(cost.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return cost[a] < cost[b] || (cost[a] == cost[b] && a < b); });
  std::vector<int> chosen;
  for (int i : order) {
    if (static_cast<int>(chosen.size()) >= count || !std::isfinite(cost[i])) break;
    bool far = true;
    for (int c : chosen) far = far && (coords.row(i) - coords.row(c)).norm() >= separation;
    if (far) chosen.push_back(i);
  }
  return chosen;
}

}  // namespace

Result<SolveResult> solve_targets(const Space& space, const SpaceQuantities& quantities,
                                  const std::vector<QuantityTarget>& targets,
                                  const SolveOptions& options) {
  if (targets.empty()) return Error{"solve: no targets given (--target NAME=VALUE)"};
  const int n = space.sample_count();
  if (n == 0 || static_cast<int>(quantities.samples.size()) != n)
    return Error{"solve: the space has no samples to search"};
  if (options.neighbors < 1 || options.starts < 1 || options.max_evaluations < 1)
    return Error{"solve: neighbors, starts and evaluations must be at least 1"};
  std::vector<double> cost(n);
  for (int i = 0; i < n; ++i) cost[i] = target_cost(targets, quantities.samples[i]);
  for (const QuantityTarget& t : targets) {
    bool measurable = false;
    for (int i = 0; i < n && !measurable; ++i) {
      const std::vector<double> v = quantities.samples[i].values(t.id);
      measurable = std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    }
    if (!measurable)
      return Error{std::string("solve: this space's motions have no ") + quantity_info(t.id).name +
                   " (the skeleton lacks the joint it measures)"};
  }

  const int d = space.dims();
  const Eigen::VectorXd lo = space.coords.colwise().minCoeff().transpose();
  const Eigen::VectorXd hi = space.coords.colwise().maxCoeff().transpose();
  // A step of about the samples' spacing: small enough to stay in the start's basin,
  // large enough to cross to the neighbouring samples.
  const double extent = (hi - lo).norm();
  const double step = std::max(space.max_spacing, 1e-3 * std::max(extent, 1e-9));
  const std::vector<int> starts = separated_starts(space.coords, cost, options.starts, 2 * step);

  Objective objective{&space, &quantities, &targets, quantities.options, {}, 0, INFINITY, {}};
  objective.measure.mask = target_mask(targets);
  objective.synthesis.neighbors = options.neighbors;
  SolveResult result;
  result.best_sample = starts.empty() ? 0 : starts[0];
  result.best_sample_cost = cost[result.best_sample];
  objective.best_point = space.coords.row(result.best_sample).transpose();
  objective.best_cost = cost[result.best_sample];

  const int per_start = std::max(d + 2, options.max_evaluations / std::max<int>(1, starts.size()));
  for (int s : starts) {
    nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, static_cast<unsigned>(d));
    if (!opt) return Error{"solve: could not create the local search"};
    std::vector<double> lower(lo.data(), lo.data() + d), upper(hi.data(), hi.data() + d);
    std::vector<double> dx(d, step), x(d);
    for (int a = 0; a < d; ++a) x[a] = space.coords(s, a);
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, nlopt_objective, &objective);
    nlopt_set_initial_step(opt, dx.data());
    nlopt_set_maxeval(opt, per_start);
    nlopt_set_xtol_abs1(opt, 1e-6 * std::max(extent, 1e-9));
    // Well inside every tolerance: a hundredth of it per target.
    nlopt_set_stopval(opt, 1e-4);
    double minimum = 0;
    nlopt_optimize(opt, x.data(), &minimum);  // the objective keeps the best point it saw
    nlopt_destroy(opt);
    if (objective.best_cost <= 1e-4) break;
  }

  result.point = objective.best_point;
  result.evaluations = objective.evaluations;
  SynthesisOptions so;
  so.neighbors = options.neighbors;
  Result<SynthesisResult> final_motion = synthesize(space, result.point, so);
  if (!final_motion) return Error{final_motion.error()};
  result.motion = std::move(final_motion->motion);
  result.achieved = measure_quantities(result.motion, quantities.joints, quantities.options);
  result.cost = target_cost(targets, result.achieved);
  for (const QuantityTarget& t : targets) {
    result.errors.push_back(target_error(t, result.achieved));
    result.outside_reachable = result.outside_reachable || !result.errors.back().reached();
  }
  return result;
}

}  // namespace manimo
