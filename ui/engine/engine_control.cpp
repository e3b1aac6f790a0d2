#include "ui/engine/engine_control.h"

#include <mutex>

#include "core/control/semantic_directions.h"
#include "core/control/solve.h"
#include "core/control/wrist_correction.h"
#include "core/space/space.h"

namespace manimo::ui {

namespace {

// The quantities of the space solved last: a drag solves the same space every frame.
std::shared_ptr<const SpaceQuantities> quantities_of(const std::shared_ptr<const void>& data,
                                                     const Space& space) {
  static std::mutex mutex;
  static std::weak_ptr<const void> last_space;
  static std::shared_ptr<const SpaceQuantities> last;
  std::lock_guard<std::mutex> lock(mutex);
  if (last && !last_space.owner_before(data) && !data.owner_before(last_space) &&
      !last_space.expired())
    return last;
  last = std::make_shared<const SpaceQuantities>(measure_space_quantities(space));
  last_space = data;
  return last;
}

}  // namespace

Result<TargetSolveOutput> core_solve_target(const SpaceView& view, const std::string& text,
                                            bool exact, int k) {
  const Space* space = static_cast<const Space*>(view.engine_data.get());
  if (!space) return Error{"this space has no engine data to solve in"};
  auto target = parse_quantity_target(text);
  if (!target) return Error{target.error()};
  const std::shared_ptr<const SpaceQuantities> q = quantities_of(view.engine_data, *space);
  SolveOptions options;
  options.neighbors = std::max(1, k);
  auto r = solve_targets(*space, *q, {*target}, options);
  if (!r) return Error{r.error()};
  TargetSolveOutput out;
  out.point.assign(r->point.data(), r->point.data() + r->point.size());
  out.error_before = r->errors[0].error;
  out.error = out.error_before;
  out.outside = r->outside_reachable;
  if (exact) {
    Eigen::Vector3d goal(target->value[0], target->value[1], target->value[2]);
    auto c = correct_wrist(r->motion, q->joints, target->id, goal, q->options);
    if (!c) return Error{c.error()};
    out.error = c->error_after_cm;
    out.max_joint_change_deg = c->max_joint_change_deg;
  }
  const BodyStartFrame frame = body_start_frame(r->motion, q->joints);
  const Eigen::Vector3d world =
      frame.to_world(Eigen::Vector3d(target->value[0], target->value[1], target->value[2]));
  out.target_world = {world.x(), world.y(), world.z()};
  const Eigen::Vector3d x = frame.direction_to_world(Eigen::Vector3d::UnitX());
  const Eigen::Vector3d z = frame.direction_to_world(Eigen::Vector3d::UnitZ());
  out.body_x_world = {x.x(), x.y(), x.z()};
  out.body_z_world = {z.x(), z.y(), z.z()};
  out.motion = std::move(r->motion);
  return out;
}

void add_control_view(const Space& space, SpaceView& view) {
  const SpaceQuantities q = measure_space_quantities(space);
  const std::vector<QuantityColumnValues> columns = quantity_columns(q);
  view.quantities.clear();
  for (const QuantityColumnValues& c : columns) {
    QuantityColumn col;
    col.name = c.name;
    col.unit = c.unit;
    col.values = c.values;
    col.constant = c.constant;
    if (!c.constant && space.dims() >= 2) {
      const GradientField f = gradient_field(space.coords, c.values, 9);
      for (size_t i = 0; i < f.points.size(); ++i)
        col.arrows.push_back(
            {f.points[i].x(), f.points[i].y(), f.gradients[i].x(), f.gradients[i].y()});
    }
    view.quantities.push_back(std::move(col));
  }
  view.directions.clear();
  if (space.dims() >= 2)
    for (const SemanticDirection& d : principal_directions(space.coords, columns))
      view.directions.push_back({d.direction(0), d.direction(1), d.quantity, d.change_per_unit});
}

}  // namespace manimo::ui
