// Solving for a target: the point of a space whose synthesis best meets targets for one or
// more quantities. Two stages: every sample's quantities are already known (a sample's
// point synthesises exactly that sample), so the best samples are the starts; then a
// derivative-free local search (NLopt's Nelder-Mead) moves the point, evaluating the real
// objective each time: synthesis at the point (tens of microseconds) and the targets'
// quantities of its motion.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/control/space_quantities.h"
#include "core/control/target.h"
#include "core/motion/motion.h"
#include "core/space/space.h"

namespace manimo {

struct SolveOptions {
  int neighbors = 4;          // k of the synthesis, as `manimo synth` uses
  int starts = 6;             // local searches, from the best well-separated samples
  int max_evaluations = 400;  // syntheses over all starts
};

struct SolveResult {
  Eigen::VectorXd point;
  Motion motion;  // the synthesis at `point`
  MotionQuantities achieved;
  std::vector<TargetError> errors;  // one per target, in the targets' order
  double cost = 0;                  // target_cost at `point`
  double best_sample_cost = 0;      // the first stage's best
  int best_sample = -1;
  int evaluations = 0;  // syntheses run by the local search
  // Some target is not met within its tolerance even at the best point: the target lies
  // outside what the space can reach (the point is then the nearest it gets).
  bool outside_reachable = false;
};

// Errors: no targets, a target whose quantity the space's skeleton cannot measure (no
// wrist), a space without samples.
Result<SolveResult> solve_targets(const Space& space, const SpaceQuantities& quantities,
                                  const std::vector<QuantityTarget>& targets,
                                  const SolveOptions& options = {});

}  // namespace manimo
