// Links against an installed fovx and checks three results that follow from the definitions alone:
// a quarter turn about z takes x to y (EQ-2.3), l(0.5) = 0 and l(0.7) = ln(0.7 / 0.3) (EQ-2.58), and a
// ray into an empty map leaves its end cell occupied and a cell halfway free (ALG-ray-update).
#include <cmath>
#include <cstdio>
#include <numbers>

#include <fovx/geometry/rotation.hpp>
#include <fovx/map/occupancy.hpp>
#include <fovx/map/occupancy_map.hpp>

int main() {
  int failures = 0;
  auto check = [&failures](bool ok, const char* what) {
    std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
    failures += ok ? 0 : 1;
  };
  const fovx::Vec3 y = fovx::rotation_z(std::numbers::pi / 2) * fovx::Vec3::UnitX();
  check((y - fovx::Vec3::UnitY()).norm() < 1e-15, "rotation_z(pi/2) maps x to y");
  check(fovx::log_odds(0.5) == 0.0, "log_odds(0.5) = 0");
  check(std::abs(fovx::log_odds(0.7) - std::log(0.7 / 0.3)) < 1e-15, "log_odds(0.7) = ln(0.7/0.3)");

  fovx::InverseSensorModel model;  // σ_l = 3 cm; η_l half of what EQ-2.26 admits, so the hit carries evidence
  model.eta = 0.5 * fovx::max_admissible_eta(model.sigma_m, model.p_unknown);
  fovx::OccupancyMap map(0.1, true);
  map.integrate_ray(fovx::Vec3(0.05, 0.05, 0.05), fovx::Vec3(2.05, 0.05, 0.05), model, fovx::FreeMarkingRule::plain());
  const octomap::OcTreeNode* end = map.tree().search(2.05, 0.05, 0.05);
  const octomap::OcTreeNode* middle = map.tree().search(1.05, 0.05, 0.05);
  check(end != nullptr && end->getLogOdds() > 0.0f, "the ray's end cell is occupied");
  check(middle != nullptr && middle->getLogOdds() < 0.0f, "a cell halfway along the ray is free");
  return failures == 0 ? 0 : 1;
}
