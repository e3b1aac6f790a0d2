// The plot's physical-control overlays (drawn by the plot panel after the points).
#pragma once
#include <imgui.h>

#include "ui/actions/editor_state.h"

namespace manimo::ui {

void draw_control_overlays(ImDrawList* dl, const SpaceView& space, const PlotState& plot,
                           const ScreenRect& rect, const TargetState& target);

}  // namespace manimo::ui
