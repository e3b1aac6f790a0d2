// The plot's regions of influence, computed where a test can check them (not in the panel).
#include "core/embed/influence_radii.h"
#include "ui/actions/editor_actions.h"

namespace manimo::ui {

const std::vector<double>& editor_influence_radii(LoadedSpace& space) {
  const SpaceView& s = space.view;
  if (space.influence_radius.size() == s.points.size()) return space.influence_radius;
  const std::vector<Vec2d> pts = plot_positions(s, space.plot.axes);
  Eigen::MatrixXd xy(static_cast<Eigen::Index>(pts.size()), 2);
  for (size_t i = 0; i < pts.size(); ++i)
    xy.row(static_cast<Eigen::Index>(i)) << pts[i].x, pts[i].y;
  space.influence_radius = influence_radii(xy);
  return space.influence_radius;
}

}  // namespace manimo::ui
