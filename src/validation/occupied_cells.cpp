#include "fovx/validation/occupied_cells.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/map/leaf_comparison.hpp"
#include "fovx/map/octree_integration.hpp"

namespace fovx {
namespace {

void sort_unique(std::vector<std::uint64_t>& keys) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

void require_same_resolution(const OccupiedCells& a, const OccupiedCells& b, const char* name) {
  if (a.resolution_m != b.resolution_m) {
    throw InvalidArgument(name, "has cells of " + std::to_string(b.resolution_m) + " m, the other set of " +
                                    std::to_string(a.resolution_m) + " m: no cell-by-cell comparison");
  }
}

}  // namespace

std::uint64_t packed_key(const octomap::OcTreeKey& key) {
  return (static_cast<std::uint64_t>(key[0]) << 32) | (static_cast<std::uint64_t>(key[1]) << 16) | key[2];
}

octomap::OcTreeKey unpacked_key(std::uint64_t packed) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(packed >> 32), static_cast<octomap::key_type>(packed >> 16),
                            static_cast<octomap::key_type>(packed));
}

OccupiedCells occupied_cells(const octomap::OcTree& tree) {
  OccupiedCells cells{tree.getResolution(), {}};
  for_each_known_region(tree, tree, [&](const CellRegion& r) {
    if (*r.log_odds_a < tree.getOccupancyThresLog()) return;
    for_each_cell_key(r, [&](const octomap::OcTreeKey& key) { cells.keys.push_back(packed_key(key)); });
  });
  sort_unique(cells.keys);
  return cells;
}

OccupiedCells cells_of_points(const std::vector<Vec3>& points_o, double resolution_m, std::string_view argument) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) throw InvalidArgument("resolution_m", "must be finite and > 0");
  const octomap::OcTree tree(resolution_m);
  OccupiedCells cells{resolution_m, {}};
  cells.keys.reserve(points_o.size());
  for (std::size_t i = 0; i < points_o.size(); ++i) {
    const Vec3& p = points_o[i];
    octomap::OcTreeKey key;
    if (!inside_octree_cube(p, resolution_m) ||
        !tree.coordToKeyChecked(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), key)) {
      throw InvalidArgument(std::string(argument), "point " + std::to_string(i) + " is not finite or outside the tree");
    }
    cells.keys.push_back(packed_key(key));
  }
  sort_unique(cells.keys);
  return cells;
}

OccupiedCells union_of(const OccupiedCells& a, const OccupiedCells& b) {
  require_same_resolution(a, b, "b");
  OccupiedCells u{a.resolution_m, {}};
  u.keys.reserve(a.keys.size() + b.keys.size());
  std::set_union(a.keys.begin(), a.keys.end(), b.keys.begin(), b.keys.end(), std::back_inserter(u.keys));
  return u;
}

OccupiedCells difference_of(const OccupiedCells& a, const OccupiedCells& b) {
  require_same_resolution(a, b, "b");
  OccupiedCells d{a.resolution_m, {}};
  std::set_difference(a.keys.begin(), a.keys.end(), b.keys.begin(), b.keys.end(), std::back_inserter(d.keys));
  return d;
}

OccupiedCells cells_in_box(const OccupiedCells& cells, const Vec3& min_o_m, const Vec3& max_o_m) {
  const octomap::OcTree tree(cells.resolution_m);
  const double half = 0.5 * cells.resolution_m;
  OccupiedCells inside{cells.resolution_m, {}};
  for (const std::uint64_t k : cells.keys) {
    const octomap::point3d c = tree.keyToCoord(unpacked_key(k));
    const Vec3 centre(c.x(), c.y(), c.z());
    if (((centre.array() + half) >= min_o_m.array()).all() && ((centre.array() - half) <= max_o_m.array()).all()) inside.keys.push_back(k);
  }
  return inside;
}

ContingencyTable contingency_table(const OccupiedCells& test, const OccupiedCells& signal, long long n) {
  require_same_resolution(test, signal, "signal");
  if (n < test.count() || n < signal.count()) throw InvalidArgument("n", "is smaller than a set of occupied cells");
  ContingencyTable t;
  auto a = test.keys.begin();
  auto b = signal.keys.begin();
  while (a != test.keys.end() && b != signal.keys.end()) {
    if (*a < *b) {
      ++a;
    } else if (*b < *a) {
      ++b;
    } else {
      ++t.n_hi;
      ++a;
      ++b;
    }
  }
  t.n_tr = signal.count();
  t.n_fa = test.count() - t.n_hi;
  t.n = n;
  return t;
}

std::unique_ptr<octomap::OcTree> tree_of(const OccupiedCells& cells, float log_odds) {
  auto tree = std::make_unique<octomap::OcTree>(cells.resolution_m);
  for (const std::uint64_t k : cells.keys) tree->setNodeValue(unpacked_key(k), log_odds, true);
  tree->updateInnerOccupancy();
  return tree;
}

}  // namespace fovx
