#include "map/octree_integration.hpp"

#include "core/invalid_argument.hpp"
#include "map/occupancy.hpp"

namespace fovx {

void configure_clamping(octomap::OcTree& tree, bool clamping) {
  tree.setClampingThresMin(clamping ? 0.1192 : 1e-12);
  tree.setClampingThresMax(clamping ? 0.971 : 1.0 - 1e-12);
}

octomap::OcTreeKey octree_key(const CellIndex& key) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(key.x()), static_cast<octomap::key_type>(key.y()),
                            static_cast<octomap::key_type>(key.z()));
}

void integrate_updates(octomap::OcTree& tree, const std::vector<CellUpdate>& updates, const IntegrationOptions& options) {
  integrate_updates_visiting(tree, updates, options, [](const octomap::OcTreeKey&, const octomap::OcTreeNode&) {});
}

}  // namespace fovx
