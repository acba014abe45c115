#include "fovx/pipeline/cylinder_cells.hpp"

namespace fovx {

std::vector<CylinderCells> seen_cylinder_cells(const sim::Scene& scene, const std::vector<Vec3>& true_hits_o, double resolution_m) {
  const std::vector<sim::ObjectBounds> bounds = sim::object_bounds(scene);
  const OccupiedCells hits = cells_of_points(true_hits_o, resolution_m);
  OccupiedCells above_ground = hits;
  for (std::size_t k = 0; k < scene.grounds.size(); ++k) {
    above_ground = difference_of(above_ground, cells_in_box(hits, bounds[k].min_o_m, bounds[k].max_o_m));
  }
  std::vector<CylinderCells> cylinders;
  for (const sim::ObjectBounds& b : bounds) {
    if (b.name.rfind("cylinder", 0) == 0) cylinders.push_back({b.name, cells_in_box(above_ground, b.min_o_m, b.max_o_m)});
  }
  return cylinders;
}

long long occupied_count(const OccupiedCells& cells, const OccupiedCells& occupied) {
  return cells.count() - difference_of(cells, occupied).count();
}

}  // namespace fovx
