// Real data and the peer side by side: the 3D scan Debian ships with liboctomap-dev (scan.dat, 88,206
// points, sensor at the origin) inserted at 0.1 m and 0.05 m with our plain per-ray insertion, with
// C(4), with OctoMap's per-ray insertRay and with OctoMap's insertPointCloud, in one run. Not a test:
// it measures and prints time ratios against insertPointCloud (the baseline) and how the leaf sets
// differ. All four use OctoMap's model (p_hit 0.7, p_miss 0.4), ours through an inverse model with a
// vanishing σ (see tests/map/insert_ray_reference_test.cpp).
//
// Usage: fovx_bench_scan_dat [path/to/scan.dat.bz2]

#include <octomap/OcTree.h>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "bench_cli.hpp"
#include "fovx/map/free_marking_approaches.hpp"

namespace {

using namespace fovx;

double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Leaves {
  long long occupied = 0, free = 0;
};

Leaves leaves_of(const octomap::OcTree& tree) {
  Leaves l;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) (tree.isNodeOccupied(*it) ? l.occupied : l.free)++;
  return l;
}

// Cells (at the finest depth) occupied in a but free or unknown in b.
long long occupied_only_in(const octomap::OcTree& a, const octomap::OcTree& b) {
  long long n = 0;
  for (auto it = a.begin_leafs(), end = a.end_leafs(); it != end; ++it) {
    if (!a.isNodeOccupied(*it)) continue;
    const octomap::OcTreeNode* other = b.search(it.getKey());
    n += other == nullptr || !b.isNodeOccupied(other);
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = "/usr/share/doc/liboctomap-dev/examples/data/scan.dat.bz2";
  CLI::App app{"OctoMap's scan.dat inserted by ours (plain, C(4)), insertRay and insertPointCloud, in one run"};
  app.add_option("file", file, "The scan (.bz2)")->check(CLI::ExistingFile)->capture_default_str();
  if (const auto status = fovx::bench::parse_failure(app, argc, argv)) return *status;
  FILE* in = popen(("bzcat " + file).c_str(), "r");
  std::vector<Vec3> points;
  double x, y, z;
  while (in != nullptr && std::fscanf(in, "%lf %lf %lf", &x, &y, &z) == 3) points.emplace_back(x, y, z);
  if (in != nullptr) pclose(in);
  if (points.empty()) {
    std::fprintf(stderr, "%s: no points (is liboctomap-dev installed, and bzip2?)\n", file.c_str());
    return 2;
  }
  InverseSensorModel model;
  model.sigma_m = 1e-7;
  model.eta = eta_for_peak_probability(0.7, model.sigma_m, model.p_unknown);
  model.z_max_m = 100.0;
  ScanRays scan;
  octomap::Pointcloud cloud;
  for (const Vec3& p : points) {
    scan.rays.push_back(LaserRay{Vec3::Zero(), Vec3(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()))});
    cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
  std::printf("scan.dat: %zu points, sensor at the origin\n", points.size());
  for (const double resolution : {0.1, 0.05}) {
    FreeMarkingMapper plain(resolution, approach_preset("plain"), model), c4(resolution, approach_preset("C4"), model);
    octomap::OcTree per_ray(resolution), point_cloud(resolution);
    const double t_plain = seconds_of([&] { plain.add_scan(scan); });
    const double t_c4 = seconds_of([&] { c4.add_scan(scan); });
    const double t_ray = seconds_of([&] {
      for (const LaserRay& ray : scan.rays) {
        const Vec3& p = ray.end_o;
        per_ray.insertRay(octomap::point3d(0, 0, 0),
                          octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
      }
    });
    const double t_cloud = seconds_of([&] { point_cloud.insertPointCloud(cloud, octomap::point3d(0, 0, 0)); });
    const Leaves lp = leaves_of(plain.tree()), lc = leaves_of(c4.tree()), lr = leaves_of(per_ray), lpc = leaves_of(point_cloud);
    std::printf("resolution %.2f m (times as ratios to insertPointCloud, %.3f s):\n", resolution, t_cloud);
    std::printf("  ours plain      %6.2f  occupied %7lld  free %7lld\n", t_plain / t_cloud, lp.occupied, lp.free);
    std::printf("  ours C(4)       %6.2f  occupied %7lld  free %7lld\n", t_c4 / t_cloud, lc.occupied, lc.free);
    std::printf("  insertRay       %6.2f  occupied %7lld  free %7lld\n", t_ray / t_cloud, lr.occupied, lr.free);
    std::printf("  insertPointCloud  1.00  occupied %7lld  free %7lld\n", lpc.occupied, lpc.free);
    std::printf("  cells occupied by ours plain but not by insertPointCloud: %lld; the other way round: %lld\n",
                occupied_only_in(plain.tree(), point_cloud), occupied_only_in(point_cloud, plain.tree()));
    std::printf("  cells occupied by C(4) but not by plain: %lld (kept from free-marking)\n", occupied_only_in(c4.tree(), plain.tree()));
  }
  std::printf(
      "insertPointCloud updates every cell once per cloud and lets a hit win over the misses in the same "
      "cloud; per-ray insertion lets later rays free cells that earlier rays hit.\n");
  return 0;
}
