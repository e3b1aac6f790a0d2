#include "render/mesh.h"

#include <cmath>

namespace manimo::render {

namespace {
constexpr float kPi = 3.14159265358979f;
}

UnitMesh make_unit_sphere(int slices, int stacks) {
  UnitMesh m;
  for (int i = 0; i <= stacks; ++i) {
    const float polar = kPi * float(i) / float(stacks);  // 0 at +Y
    for (int j = 0; j <= slices; ++j) {
      const float az = 2 * kPi * float(j) / float(slices);
      m.positions.insert(m.positions.end(), {std::sin(polar) * std::sin(az), std::cos(polar),
                                             std::sin(polar) * std::cos(az)});
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const auto a = std::uint16_t(i * row + j), b = std::uint16_t(a + row);
      const auto c = std::uint16_t(a + 1), d = std::uint16_t(b + 1);
      if (i != 0) m.indices.insert(m.indices.end(), {a, b, c});
      if (i != stacks - 1) m.indices.insert(m.indices.end(), {c, b, d});
    }
  return m;
}

UnitMesh make_unit_cylinder(int slices) {
  UnitMesh m;
  for (int j = 0; j <= slices; ++j) {
    const float az = 2 * kPi * float(j) / float(slices);
    const float x = std::sin(az), z = std::cos(az);
    m.positions.insert(m.positions.end(), {x, 0.0f, z, x, 1.0f, z});
  }
  for (int j = 0; j < slices; ++j) {
    const auto a = std::uint16_t(2 * j), b = std::uint16_t(a + 1), c = std::uint16_t(a + 2),
               d = std::uint16_t(a + 3);
    m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
  }
  return m;
}

}  // namespace manimo::render
