// The semantic-space plot: an ImGui canvas (InvisibleButton + draw list, as imgui_demo's
// "Canvas") showing the space's points, the synthesis marker with lines to its neighbours,
// pins, a legend and axis ranges, in the projection PlotState::axes (ui/model/plot_axes.h).
// Mouse: left-click/drag synthesise, right-click previews the nearest sample, wheel zooms,
// middle-drag pans; hover names the sample.
#pragma once
#include "ui/actions/editor_state.h"
#include "ui/model/engine.h"

namespace manimo::ui {

// Hit radius for right-click preview and hover, in pixels.
constexpr double kPickRadiusPx = 10;
constexpr double kMinStripPx = 6;  // a shorter shift-drag is a shift-click: no strip

// Draws the plot filling the current window's remaining content region, and applies the
// user's mouse actions through editor_actions.
void plot_panel(EditorState& state, const Engine& engine);

// Colours (ImU32) for a label index and for a normalised quantity in [0, 1].
unsigned label_colour(int label);
unsigned ramp_colour(double t);

}  // namespace manimo::ui
