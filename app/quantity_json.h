// The quantities of a motion as the control commands print them: one JSON object with
// every quantity of core/control/quantities.h by name (3-vectors as arrays), null where
// the skeleton cannot measure one.
#pragma once
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/control/quantities.h"

namespace manimo::app {

inline nlohmann::json quantity_value_json(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

inline nlohmann::json quantities_json(const MotionQuantities& q) {
  nlohmann::json out = nlohmann::json::object();
  for (const QuantityInfo& info : quantity_catalogue()) {
    const std::vector<double> v = q.values(info.id);
    if (info.size == 1) {
      out[info.name] = quantity_value_json(v[0]);
    } else {
      nlohmann::json a = nlohmann::json::array();
      for (double x : v) a.push_back(quantity_value_json(x));
      out[info.name] = a;
    }
  }
  return out;
}

}  // namespace manimo::app
