#include "core/control/target.h"

#include <cmath>
#include <cstdio>

namespace manimo {

Result<QuantityTarget> parse_quantity_target(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    return Error{"--target '" + text + "': expected NAME=VALUE (NAME one of " + quantity_names() +
                 ")"};
  std::string name = text.substr(0, eq);
  int component = -1;
  if (name.size() > 2 && name[name.size() - 2] == '.') {
    const char axis = name.back();
    component = axis == 'x' ? 0 : axis == 'y' ? 1 : axis == 'z' ? 2 : -2;
    name.resize(name.size() - 2);
  }
  const int index = quantity_index(name);
  if (index < 0)
    return Error{"--target '" + text + "': unknown quantity '" + name + "' (one of " +
                 quantity_names() + ")"};
  QuantityTarget t;
  t.id = quantity_catalogue()[index].id;
  if (component != -1 && (component < 0 || quantity_catalogue()[index].size != 3))
    return Error{"--target '" + text + "': only " + name +
                 (quantity_catalogue()[index].size == 3 ? "" : " (a 3-vector quantity)") +
                 " takes .x, .y or .z"};
  t.component = component;
  const int size = component >= 0 ? 1 : quantity_catalogue()[index].size;
  const std::string values = text.substr(eq + 1);
  size_t start = 0;
  while (true) {
    const size_t comma = values.find(',', start);
    const std::string part =
        values.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(part, &used);
    } catch (...) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(x))
      return Error{"--target '" + text + "': '" + part + "' is not a number"};
    t.value.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(t.value.size()) != size)
    return Error{"--target '" + text + "': " + name + " takes " + std::to_string(size) +
                 (size == 1 ? " number" : " numbers (X,Y,Z in the body frame, cm)") + ", got " +
                 std::to_string(t.value.size())};
  return t;
}

std::string format_quantity_target(const QuantityTarget& target) {
  std::string s = quantity_info(target.id).name;
  if (target.component >= 0) s += std::string(".") + "xyz"[target.component];
  s += '=';
  for (size_t i = 0; i < target.value.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.6g", i ? "," : "", target.value[i]);
    s += buf;
  }
  return s;
}

TargetError target_error(const QuantityTarget& target, const MotionQuantities& achieved) {
  TargetError e;
  e.target = target;
  e.achieved = achieved.values(target.id);
  if (target.component >= 0) e.achieved = {e.achieved[target.component]};
  const QuantityInfo& info = quantity_info(target.id);
  double sum = 0;
  for (size_t i = 0; i < target.value.size() && i < e.achieved.size(); ++i) {
    const double d = e.achieved[i] - target.value[i];
    sum += d * d;
  }
  e.error = std::isfinite(sum) ? std::sqrt(sum) : INFINITY;
  double magnitude = 0;
  for (double v : target.value) magnitude += v * v;
  // A relative tolerance never shrinks below a thousandth of the unit (a target of 0).
  e.tolerance =
      info.relative ? std::max(1e-3, info.tolerance * std::sqrt(magnitude)) : info.tolerance;
  return e;
}

double target_cost(const std::vector<QuantityTarget>& targets, const MotionQuantities& achieved) {
  double cost = 0;
  for (const QuantityTarget& t : targets) {
    const TargetError e = target_error(t, achieved);
    if (!std::isfinite(e.error)) return INFINITY;
    cost += (e.error / e.tolerance) * (e.error / e.tolerance);
  }
  return cost;
}

QuantityMask target_mask(const std::vector<QuantityTarget>& targets) {
  QuantityMask m;
  m.fill(false);
  for (const QuantityTarget& t : targets) m[static_cast<int>(t.id)] = true;
  return m;
}

}  // namespace manimo
