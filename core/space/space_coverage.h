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

// Fills the holes space_coverage finds (after re-embedding, dense samples crowd some parts of
// the hull and leave others empty). While a grid point inside the hull is farther than the
// threshold (max_spacing) from every sample, the uncovered point nearest to the samples is
// taken, and a sample is added on the way from its nearest sample to it, at 0.99 of the
// threshold from that sample (so no sample's nearest-neighbour spacing exceeds the threshold
// and the threshold stays): the synthesis there (eqs. 4-5, `neighbors` nearest samples),
// stored as a recipe over those samples, at that point. Repeats if max_spacing shrank. At
// most `max_added` samples. Returns the number added (0 for spaces space_coverage skips).
int fill_coverage_holes(Space& space, int neighbors = 4, int grid = 200, int max_added = 4000);

// The build's last step for a resampled space (space_builder.h, live_reembed.h): fills the
// holes (4 neighbours, a 200 x 200 grid, at most 4 x parameters.samples added within
// kMaxSpaceSamples) and adds a "dense set: ..." note saying how much was uncovered.
void fill_hull_holes(Space& space);

}  // namespace manimo
