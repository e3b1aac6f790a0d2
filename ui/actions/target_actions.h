// Solving the active space for the editor's wrist target (ui/model/target_state.h): the
// point it finds is synthesised and shown like a clicked point, and the `--log` line is
//   solve target=wrist_end=-20,120,40 point=0.1,-0.2 error=0.42
#pragma once
#include "ui/actions/editor_state.h"
#include "ui/model/engine.h"

namespace manimo::ui {

// Solves for state.target; on success the synthesis shows the solved motion (with the exact
// correction when state.target.exact), the status shows the residual, and the log gets
// the solve line. Failures are one error message; the state stays as it was.
bool editor_solve_target(EditorState& state, const Engine& engine);

}  // namespace manimo::ui
