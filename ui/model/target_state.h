// The editor's wrist target (the Target row of the point panel): what the user asks for
// and what the last solve gave. Editing the value re-solves at once, so dragging it moves
// the solved point live.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace manimo::ui {

struct TargetState {
  bool enabled = false;
  int quantity = 1;                           // 0 = wrist_peak, 1 = wrist_end
  std::array<double, 3> value{-20, 120, 40};  // cm, the body frame at the motion's start
  bool exact = false;                         // finish with the two-bone IK correction

  // The last solve (valid when solved): the point it chose and what remained.
  bool solved = false;
  std::string text;  // the target as --target writes it ("wrist_end=-20,120,40")
  std::vector<double> point;
  double error_cm = 0;         // after the correction when exact
  double error_before_cm = 0;  // the solver's own error (== error_cm without exact)
  double max_joint_change_deg = 0;
  bool outside = false;           // the space does not reach the target within 2 cm
  std::array<double, 3> world{};  // the target in the 3D view's world space (its marker)
  std::array<double, 3> body_x_world{1, 0, 0}, body_z_world{0, 0, 1};  // TargetSolveOutput's
  bool gizmo_dragging = false;           // the marker in the 3D view is being dragged
  bool gizmo_logged = false;             // its screen position went to the log (`gizmo x=.. y=..`)
  std::array<double, 2> gizmo_screen{};  // where the marker was drawn last (window pixels)
  int solves = 0;                        // tests count them
  bool layout_logged = false;  // the fields' screen positions went to the log (`layout ...`)
};

// "wrist_peak" or "wrist_end".
const char* target_quantity_name(int quantity);
// The --target text of the state's value: "wrist_end=-20,120,40".
std::string target_text(const TargetState& target);

}  // namespace manimo::ui
