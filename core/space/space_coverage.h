// How well the samples of a 2-D space cover the clips' convex hull: the share of a fine grid
// inside the hull that is farther than the space's `outside` threshold (max_spacing) from
// every sample. Synthesis at such a point is flagged `outside` although it lies between clips.
#pragma once
#include "core/space/space.h"

namespace manimo {

struct Coverage {
  int grid_points = 0;  // grid points inside the clips' convex hull
  int uncovered = 0;    // of those, farther than `threshold` from every sample
  double threshold = 0;
  double fraction() const { return grid_points ? double(uncovered) / grid_points : 0.0; }
};

// grid x grid points over the clips' bounding box in space.coords. Spaces that are not 2-D,
// or have fewer than 3 clips, give an empty Coverage.
Coverage space_coverage(const Space& space, int grid = 200);

}  // namespace manimo
