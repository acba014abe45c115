// Our plain insertion against OctoMap's own per-ray insertion (octomap::OcTree::insertRay) on a subset
// of the real 3D scan Debian ships with liboctomap-dev: with an inverse model that is OctoMap's (a
// constant miss probability before the hit, the hit probability at it) the two trees are identical.
#include <octomap/OcTree.h>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>

#include "fovx/map/free_marking_approaches.hpp"

namespace {

using namespace fovx;

const char* const kScanDat = "/usr/share/doc/liboctomap-dev/examples/data/scan.dat.bz2";

// The first points of scan.dat (sensor at the origin). Without them the test fails: a stand-in would
// claim a comparison on real data that was not made.
std::vector<Vec3> reference_points(std::size_t count) {
  std::vector<Vec3> points;
  if (std::filesystem::exists(kScanDat)) {
    if (FILE* in = popen((std::string("bzcat ") + kScanDat).c_str(), "r")) {
      double x, y, z;
      while (points.size() < count && std::fscanf(in, "%lf %lf %lf", &x, &y, &z) == 3) points.emplace_back(x, y, z);
      pclose(in);
    }
  }
  if (points.size() < count) FAIL(kScanDat << " holds fewer than " << count << " points (liboctomap-dev and bzip2 provide it)");
  return points;
}

}  // namespace

TEST_CASE("plain insertion equals octomap::OcTree::insertRay ray by ray", "[map][analytic]") {
  const auto points = reference_points(3000);
  // OctoMap's model: p_miss before the hit, p_hit at it. Ours with σ so small that every crossed cell's
  // Gaussian term underflows to zero, and η putting the peak at p_hit.
  InverseSensorModel model;
  model.p_free = 0.4;
  model.sigma_m = 1e-7;
  model.eta = eta_for_peak_probability(0.7, model.sigma_m, model.p_unknown);
  model.z_max_m = 100.0;
  for (const double resolution : {0.1, 0.05}) {
    octomap::OcTree reference(resolution);
    reference.setProbHit(0.7);
    reference.setProbMiss(0.4);
    FreeMarkingMapper ours(resolution, approach_preset("plain"), model);
    ScanRays scan;
    for (const Vec3& p : points) {
      reference.insertRay(octomap::point3d(0, 0, 0),
                          octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
      scan.rays.push_back(LaserRay{Vec3::Zero(), Vec3(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()))});
    }
    ours.add_scan(scan);
    const octomap::OcTree& tree = ours.tree();
    INFO("resolution " << resolution);
    CHECK(tree.getNumLeafNodes() == reference.getNumLeafNodes());
    std::size_t compared = 0, differing = 0;
    for (auto it = reference.begin_leafs(), end = reference.end_leafs(); it != end; ++it, ++compared) {
      const octomap::OcTreeNode* node = tree.search(it.getKey(), static_cast<unsigned>(it.getDepth()));
      differing += node == nullptr || node->getLogOdds() != it->getLogOdds();
    }
    CHECK(compared > 10000);
    CHECK(differing == 0);
  }
}
