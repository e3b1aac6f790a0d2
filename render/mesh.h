// Unit meshes the skeleton view instances: a sphere (joints) and an open cylinder (bones
// and trail segments). CPU-only data; render/ uploads it once.
#pragma once
#include <cstdint>
#include <vector>

namespace manimo::render {

// Positions only: on the unit sphere a vertex is its own normal; on the cylinder (radius 1,
// y from 0 to 1) the normal is (x, 0, z). Valid when every index < vertex count.
struct UnitMesh {
  std::vector<float> positions;        // xyz per vertex
  std::vector<std::uint16_t> indices;  // triangles, counter-clockwise seen from outside
  int vertex_count() const { return static_cast<int>(positions.size() / 3); }
};

UnitMesh make_unit_sphere(int slices, int stacks);
UnitMesh make_unit_cylinder(int slices);

}  // namespace manimo::render
