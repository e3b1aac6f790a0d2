#include "ui/actions/editor_state.h"

namespace manimo::ui {

LoadedSpace* active_space(EditorState& s) {
  return s.active_space >= 0 && s.active_space < static_cast<int>(s.spaces.size())
             ? &s.spaces[s.active_space]
             : nullptr;
}
const LoadedSpace* active_space(const EditorState& s) {
  return s.active_space >= 0 && s.active_space < static_cast<int>(s.spaces.size())
             ? &s.spaces[s.active_space]
             : nullptr;
}

}  // namespace manimo::ui
