// The engine seam's physical-control hooks over core/control: solving a space for a wrist
// target, and the quantity columns and semantic directions a space view shows.
#pragma once
#include <memory>
#include <string>

#include "ui/model/engine.h"

namespace manimo {
struct Space;
}

namespace manimo::ui {

// Engine::solve_target for spaces the core engine made (engine_data is a core Space).
// The space's per-sample quantities are measured once and kept for the last space solved.
Result<TargetSolveOutput> core_solve_target(const SpaceView& view, const std::string& target,
                                            bool exact, int k);

// Fills view.quantities (one column per quantity component, constant ones flagged, each
// with its gradient arrows) and view.directions (the two principal directions, labelled).
void add_control_view(const Space& space, SpaceView& view);

}  // namespace manimo::ui
