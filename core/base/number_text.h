// Numbers as error messages show them: "0.4", not "0.400000".
#pragma once
#include <cstdio>
#include <string>

namespace manimo {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace manimo
