#include "ui/model/target_state.h"

#include <cstdio>

namespace manimo::ui {

const char* target_quantity_name(int quantity) {
  return quantity == 0 ? "wrist_peak" : "wrist_end";
}

std::string target_text(const TargetState& target) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s=%.6g,%.6g,%.6g", target_quantity_name(target.quantity),
                target.value[0], target.value[1], target.value[2]);
  return buf;
}

}  // namespace manimo::ui
