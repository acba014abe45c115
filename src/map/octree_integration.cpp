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
  const double prior_log_odds = log_odds(options.prior);
  for (const CellUpdate& u : updates) {
    const double increment = log_odds(u.p) - prior_log_odds;
    tree.updateNode(octree_key(u.key), static_cast<float>(increment));
  }
}

}  // namespace fovx
