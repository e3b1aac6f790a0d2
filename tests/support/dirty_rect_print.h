// doctest prints DirtyRect values in failed checks through this.
#pragma once
#include <ostream>
#include <vector>

#include "render/dirty_rects.h"

namespace manimo::render {
inline std::ostream& operator<<(std::ostream& os, const DirtyRect& r) {
  return os << "{" << r.x0 << ", " << r.y0 << ", " << r.x1 << ", " << r.y1 << "}";
}
}  // namespace manimo::render

namespace manimo::test {
using Rects = std::vector<manimo::render::DirtyRect>;
}  // namespace manimo::test
