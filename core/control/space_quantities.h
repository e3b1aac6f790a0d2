// The quantities of every sample of a space, measured once per space: the solver's
// first search runs over them, and the editor colours the plot by them.
#pragma once
#include <string>
#include <vector>

#include "core/control/quantities.h"
#include "core/space/space.h"

namespace manimo {

// Valid when samples.size() == the space's sample count.
struct SpaceQuantities {
  QuantityJoints joints;
  QuantityOptions options;  // cyclic when the space's clips were cut to one cycle
  std::vector<MotionQuantities> samples;
};

// The joints from the space's clips; every sample measured (on up to two threads).
SpaceQuantities measure_space_quantities(const Space& space);

// One scalar column per quantity component ("wrist_peak.x", ..., "root_speed"), one value per
// sample, in the catalogue's order; a column is `constant` when it varies over the space by
// less than half a target's tolerance (the wrist height of the step-overs, the cadence of
// time-normalised walks) or has no finite value.
struct QuantityColumnValues {
  std::string name;
  std::string unit;
  std::vector<double> values;
  bool constant = false;
};
std::vector<QuantityColumnValues> quantity_columns(const SpaceQuantities& quantities);

}  // namespace manimo
