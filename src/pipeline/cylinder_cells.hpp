#pragma once
// What a map keeps of a scene's thin vertical structures (meadow's goal posts, §3.2.5 and §4.6.2): the
// cells holding a true laser hit on each vertical cylinder, and how many of them a map holds occupied.
// A measure for the free-marking study and the map summary, no equation of the dissertation.

#include <string>
#include <vector>

#include "fovx/geometry/types.hpp"
#include "fovx/sim/scene.hpp"
#include "fovx/validation/occupied_cells.hpp"

namespace fovx {

struct CylinderCells {
  std::string name;    ///< as sim::object_bounds names it, "cylinder (post)"
  OccupiedCells seen;  ///< cells with a true hit inside the cylinder's bounds, those touching a ground left out
};

/// One entry per cylinder of the scene, in its order. The cells touching a ground count for the ground,
/// as in fovx validate's objects. true_hits_o finite, resolution_m > 0 (cells_of_points).
std::vector<CylinderCells> seen_cylinder_cells(const sim::Scene& scene, const std::vector<Vec3>& true_hits_o, double resolution_m);

/// How many of the cells are occupied in the map; both of one resolution (an InvalidArgument naming b
/// otherwise).
long long occupied_count(const OccupiedCells& cells, const OccupiedCells& occupied);

}  // namespace fovx
