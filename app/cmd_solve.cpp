// manimo solve SPACE --target NAME=V[,V,V] [--target ...] -o OUT.bvh [--exact] [--neighbors K]
// Finds the point of the space whose synthesis best meets the targets (core/control/solve.h),
// writes its motion and prints one JSON line: the point, the achieved quantities, each
// target's remaining error and whether the targets lie outside what the space reaches.
// --exact then moves the wrist onto a wrist_peak / wrist_end target with two-bone IK
// (core/control/wrist_correction.h) and reports the error before and after and the largest
// joint-angle change.
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_output.h"
#include "app/quantity_json.h"
#include "core/bvh/bvh.h"
#include "core/control/solve.h"
#include "core/control/wrist_correction.h"
#include "core/space/space_file.h"

namespace manimo::app {
namespace {

using nlohmann::json;

struct SolveArgs {
  std::string space, output;
  std::vector<std::string> targets;
  bool exact = false;
  int neighbors = 4;
};

int run_solve(const SolveArgs& a) {
  std::vector<QuantityTarget> targets;
  for (const std::string& t : a.targets) {
    auto parsed = parse_quantity_target(t);
    if (!parsed) return fail(parsed.error());
    targets.push_back(*parsed);
  }
  if (a.neighbors < 1)
    return fail("--neighbors must be at least 1 (got " + std::to_string(a.neighbors) + ")");
  const QuantityTarget* wrist_target = nullptr;
  for (const QuantityTarget& t : targets)
    if (!wrist_target && (t.id == QuantityId::wrist_peak || t.id == QuantityId::wrist_end))
      wrist_target = &t;
  if (a.exact && !wrist_target)
    return fail("--exact corrects a wrist_peak or wrist_end target; none was given");
  auto space = load_space(a.space);
  if (!space) return fail(space.error());
  const SpaceQuantities quantities = measure_space_quantities(*space);
  SolveOptions options;
  options.neighbors = a.neighbors;
  const auto t0 = std::chrono::steady_clock::now();
  auto solved = solve_targets(*space, quantities, targets, options);
  if (!solved) return fail(solved.error());
  const double solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  SolveResult& r = *solved;

  json exact = nullptr;
  if (a.exact) {
    // A single-component target (wrist_end.y) keeps the other components as solved.
    const bool peak = wrist_target->id == QuantityId::wrist_peak;
    Eigen::Vector3d goal = peak ? r.achieved.wrist_peak : r.achieved.wrist_end;
    if (wrist_target->component >= 0)
      goal(wrist_target->component) = wrist_target->value[0];
    else
      goal =
          Eigen::Vector3d(wrist_target->value[0], wrist_target->value[1], wrist_target->value[2]);
    auto c = correct_wrist(r.motion, quantities.joints, wrist_target->id, goal, quantities.options);
    if (!c) return fail(c.error());
    r.achieved = measure_quantities(r.motion, quantities.joints, quantities.options);
    r.errors.clear();
    r.outside_reachable = false;
    for (const QuantityTarget& t : targets) {
      r.errors.push_back(target_error(t, r.achieved));
      r.outside_reachable = r.outside_reachable || !r.errors.back().reached();
    }
    exact = {{"target", format_quantity_target(*wrist_target)},
             {"error_before", c->error_before_cm},
             {"error_after", c->error_after_cm},
             {"max_joint_change_deg", c->max_joint_change_deg},
             {"full_from_frame", c->plateau_begin},
             {"full_to_frame", c->plateau_end},
             {"arm_reached", c->reached}};
  }
  if (auto w = write_bvh(a.output, r.motion); !w) return fail(w.error());

  json per_target = json::array();
  double worst = 0;
  for (const TargetError& e : r.errors) {
    json achieved = json::array();
    for (double v : e.achieved) achieved.push_back(quantity_value_json(v));
    per_target.push_back({{"target", format_quantity_target(e.target)},
                          {"achieved", achieved},
                          {"error", quantity_value_json(e.error)},
                          {"tolerance", e.tolerance},
                          {"reached", e.reached()}});
    worst = std::max(worst, e.error);
  }
  const std::vector<double> point(r.point.data(), r.point.data() + r.point.size());
  json out = {{"file", a.output},
              {"point", point},
              {"achieved", quantities_json(r.achieved)},
              {"targets", per_target},
              {"error", quantity_value_json(worst)},
              {"outside_reachable", r.outside_reachable},
              {"best_sample", r.best_sample},
              {"evaluations", r.evaluations},
              {"solve_ms", solve_ms},
              {"exact", exact}};
  if (r.outside_reachable)
    std::fprintf(stderr,
                 "solve: note: a target lies outside what this space reaches; the point is the "
                 "nearest it gets (error %.4g)\n",
                 worst);
  print_json_line(out, "solve");
  return 0;
}

}  // namespace

void add_solve_command(CLI::App& cli, Action& action) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* c = cli.add_subcommand(
      "solve", "Find the point of a space whose motion meets quantity targets; write it as BVH");
  c->add_option("SPACE", args->space, "The space file")->required();
  c->add_option("--target", args->targets,
                "NAME=V[,V,V]: wrist_peak, wrist_end (X,Y,Z cm in the body frame, or "
                "NAME.x/.y/.z=V), foot_clearance_left/right (cm), root_speed (cm/s), cadence "
                "(steps/min), turn_rate (deg/s); repeatable")
      ->required();
  c->add_option("-o,--output", args->output, "The BVH file to write")->required();
  c->add_flag("--exact", args->exact,
              "Finish with a two-bone IK correction so the wrist meets a wrist target");
  c->add_option("--neighbors", args->neighbors, "k nearest samples to blend")
      ->capture_default_str();
  c->callback([args, &action] { action = [args] { return run_solve(*args); }; });
}

}  // namespace manimo::app
