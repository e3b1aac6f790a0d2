#include "core/control/space_quantities.h"

#include <algorithm>
#include <cmath>

#include "core/base/parallel_for.h"

namespace manimo {

SpaceQuantities measure_space_quantities(const Space& space) {
  SpaceQuantities q;
  std::vector<const Motion*> clips;
  for (int i = 0; i < space.clip_count() && i < space.sample_count(); ++i)
    clips.push_back(&space.samples[i]);
  q.joints = quantity_joints_of(clips);
  // The space knows its body root and facing axis better than one analysis of its clips.
  q.joints.body_root = space.body_root;
  q.joints.forward_local = space.body_forward_local;
  q.options.cyclic = space.cyclic;
  q.samples.resize(space.samples.size());
  parallel_for(space.sample_count(), [&](int i) {
    q.samples[i] = measure_quantities(space.samples[i], q.joints, q.options);
  });
  return q;
}

std::vector<QuantityColumnValues> quantity_columns(const SpaceQuantities& quantities) {
  std::vector<QuantityColumnValues> columns;
  static const char* const kAxes[] = {".x", ".y", ".z"};
  for (const QuantityInfo& info : quantity_catalogue())
    for (int c = 0; c < info.size; ++c) {
      QuantityColumnValues col;
      col.name = std::string(info.name) + (info.size > 1 ? kAxes[c] : "");
      col.unit = info.unit;
      double lo = INFINITY, hi = -INFINITY;
      for (const MotionQuantities& m : quantities.samples) {
        const double v = m.values(info.id)[c];
        col.values.push_back(v);
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
      // Constant: it varies by less than half the error a target of it may have (the
      // grabs' turn rate wobbles by a fraction of a degree per second).
      double mean = 0;
      int finite = 0;
      for (double v : col.values)
        if (std::isfinite(v)) mean += v, ++finite;
      mean = finite ? mean / finite : 0;
      const double tol = info.relative ? info.tolerance * std::abs(mean) : info.tolerance;
      col.constant = !(hi - lo >= 0.5 * std::max(tol, 1e-3));
      columns.push_back(std::move(col));
    }
  return columns;
}

}  // namespace manimo
