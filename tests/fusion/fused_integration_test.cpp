// spec: ALG-fused-integration
// The fused map OT_F: the order of events, the approximated points of a painted wall with the models
// their geometry asks for (by hand), and the bypass: without usable camera frames the fused map is the
// laser-only map, cell for cell.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <limits>

#include <cmath>

#include "fovx/map/grid_index.hpp"
#include "fovx/map/leaf_comparison.hpp"
#include "fovx/pipeline/dataset_fusion.hpp"
#include "support/cameras.hpp"
#include "support/geometry_generators.hpp"
#include "support/wall_scene.hpp"

using namespace fovx;
using fovx::test::band_edges;
using fovx::test::scan_on;

namespace {

const InverseSensorModel kLaser = inverse_model_presets::laser_hit_p08();

Camera scene_camera() { return test::pinhole_camera(640, 480, 500.0); }

Snapshot snapshot_of(const std::vector<ScanRays>& scans, const cv::Mat& edges) {
  std::vector<const ScanRays*> buffer;
  for (const ScanRays& s : scans) buffer.push_back(&s);
  return make_snapshot(edges, buffer, Transform<frame::c, frame::o>(), scene_camera(), snapshot_parameters_for(kLaser));
}

SnapshotRays wall_rays(const FusionModelParameters& parameters) {
  const std::vector<ScanRays> scans{scan_on(0, 1.0, test::wall), scan_on(1, 0.5, test::wall)};
  return approximated_point_rays(snapshot_of(scans, band_edges()),
                                 SnapshotInputs{scene_camera(), {}, kLaser, snapshot_parameters_for(kLaser)}, parameters);
}

FusionModelParameters coarse(double step_rad) {
  FusionModelParameters p;
  p.step_rad = step_rad;
  return p;
}

bool same_cells(const octomap::OcTree& a, const octomap::OcTree& b) {
  bool same = true;
  for_each_known_region(a, b, [&](const CellRegion& r) { same = same && r.log_odds_a && r.log_odds_b && *r.log_odds_a == *r.log_odds_b; });
  return same;
}

bool all_finite(const octomap::OcTree& tree) {
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!std::isfinite(it->getLogOdds())) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("events run in time order, a scan before an exposure at the same time", "[ALG-fused-integration][analytic]") {
  const auto events = fusion_events({0.1, 0.2, 0.3}, {0.05, 0.2, 0.35});
  const std::vector<std::pair<FusionEventKind, int>> expected{{FusionEventKind::exposure, 0}, {FusionEventKind::scan, 0},
                                                              {FusionEventKind::scan, 1},     {FusionEventKind::exposure, 1},
                                                              {FusionEventKind::scan, 2},     {FusionEventKind::exposure, 2}};
  REQUIRE(events.size() == expected.size());
  for (std::size_t k = 0; k < events.size(); ++k) {
    CHECK(events[k].kind == expected[k].first);
    CHECK(events[k].index == expected[k].second);
  }
  CHECK_THROWS_WITH(fusion_events({0.1, NAN}, {}), Catch::Contains("scan_end_times_s"));
  CHECK_THROWS_WITH(fusion_events({}, {INFINITY}), Catch::Contains("exposure_times_s"));
}

TEST_CASE("every event comes once, sorted by time, scans first among equals, each kind in input order",
          "[ALG-fused-integration][property]") {
  rc::prop("random times on a coarse grid (many ties)", [] {
    const auto scans = *rc::gen::container<std::vector<int>>(rc::gen::inRange(0, 20));
    const auto frames = *rc::gen::container<std::vector<int>>(rc::gen::inRange(0, 20));
    std::vector<double> t_scan, t_frame;
    for (int t : scans) t_scan.push_back(0.5 * t);
    for (int t : frames) t_frame.push_back(0.5 * t);
    const auto events = fusion_events(t_scan, t_frame);
    RC_ASSERT(events.size() == scans.size() + frames.size());
    std::vector<int> seen_scan(scans.size(), 0), seen_frame(frames.size(), 0);
    for (std::size_t k = 0; k < events.size(); ++k) {
      const FusionEvent& e = events[k];
      const double t =
          e.kind == FusionEventKind::scan ? t_scan[static_cast<std::size_t>(e.index)] : t_frame[static_cast<std::size_t>(e.index)];
      RC_ASSERT(t == e.t_s);
      ++(e.kind == FusionEventKind::scan ? seen_scan : seen_frame)[static_cast<std::size_t>(e.index)];
      if (k == 0) continue;
      const FusionEvent& before = events[k - 1];
      RC_ASSERT(before.t_s <= e.t_s);
      if (before.t_s == e.t_s) {
        const bool scan_after_exposure = before.kind == FusionEventKind::exposure && e.kind == FusionEventKind::scan;
        RC_ASSERT(!scan_after_exposure);
        if (before.kind == e.kind) RC_ASSERT(before.index < e.index);
      }
    }
    for (int n : seen_scan) RC_ASSERT(n == 1);
    for (int n : seen_frame) RC_ASSERT(n == 1);
  });
}

TEST_CASE("the painted wall's points get η_d from the two scan lines and η(Z) from their range", "[ALG-fused-integration][analytic]") {
  // The scans run along y = 0.5 and y = 1.0 on the wall z = 10 m: on the wall the laser trapezoid is the
  // strip between them, |kl| = 0.5 m, and a point at height y outside it is |y − 0.5| or |1 − y| from the
  // farther line. Range Z = |p̃| ≥ 10 m = Z_min.
  const SnapshotRays r = wall_rays(coarse(0.01));
  REQUIRE(r.rays.size() > 100);
  CHECK(r.no_laser_distance == 0);
  CHECK(r.sampling.points.empty());
  const double eta_l = kLaser.eta;
  int inside = 0;
  for (const PointRay& ray : r.rays) {
    CHECK(ray.origin_o == Vec3::Zero());
    REQUIRE(ray.end_o.z() == Approx(10.0).epsilon(1e-12));
    const double y = ray.end_o.y();
    const double kp = y > 1.0 ? y - 0.5 : y < 0.5 ? 1.0 - y : 0.5;
    const double eta_d = eta_l * 0.5 / kp;
    const double eta_z = eta_l * 10.0 / ray.end_o.norm();
    if (y >= 0.5 && y <= 1.0) ++inside;
    CHECK(ray.eta_d == Approx(eta_d).epsilon(1e-9));
    CHECK(ray.eta_z == Approx(eta_z).epsilon(1e-12));
    CHECK(ray.model.eta == Approx(eta_d * eta_z / eta_l).epsilon(1e-9));
    CHECK(ray.model.sigma_m == kLaser.sigma_m);                      // noise-free: σ_E at its floor σ_l
    CHECK(ray.model.z_max_m == std::numeric_limits<double>::max());  // Z_max,F = ∞ (ERR-4.22)
    CHECK(ray.model.p_free == kLaser.p_free);
  }
  CHECK(inside > 0);
}

TEST_CASE("switched off, a reduction leaves η_l in its place", "[ALG-fused-integration][analytic]") {
  FusionModelParameters p = coarse(0.01);
  p.reduce_by_distance = false;
  p.reduce_by_range = false;
  for (const PointRay& ray : wall_rays(p).rays) CHECK(ray.model.eta == kLaser.eta);
  p.reduce_by_range = true;
  for (const PointRay& ray : wall_rays(p).rays) CHECK(ray.model.eta == Approx(kLaser.eta * 10.0 / ray.end_o.norm()).epsilon(1e-12));
}

TEST_CASE("no approximated point outweighs a laser hit, and nothing non-finite enters the map", "[ALG-fused-integration][property]") {
  rc::prop("random boxes and walls in front of the camera", [] {
    const double depth = *test::uniform(4, 28), slope = *test::uniform(-0.8, 0.8);
    const auto surface = [&](double x) { return depth + slope * std::abs(x); };
    const std::vector<ScanRays> scans{scan_on(0, 1.0, surface), scan_on(1, *test::uniform(-1.0, 0.9), surface)};
    const Snapshot s = snapshot_of(scans, band_edges(*rc::gen::inRange(100, 220)));
    const SnapshotRays r = approximated_point_rays(s, SnapshotInputs{scene_camera(), {}, kLaser, snapshot_parameters_for(kLaser)},
                                                   coarse(*test::uniform(0.005, 0.03)));
    // Without clamping, so that an infinite update would stay infinite for the check below.
    OccupancyMap map(0.5, /*clamping=*/false);
    // The laser's model without its reach: a point lies beyond the laser's 30 m where Z_max,F is ∞
    // (Table 4.2, ERR-4.22), and a laser hit there would be as likely occupied as one nearer by.
    InverseSensorModel laser_beyond_reach = kLaser;
    laser_beyond_reach.z_max_m = std::numeric_limits<double>::max();
    bool beyond_laser = false;
    for (const PointRay& ray : r.rays) {
      RC_ASSERT(ray.end_o.allFinite());
      RC_ASSERT(ray.model.eta <= kLaser.eta);
      RC_ASSERT(ray.model.sigma_m >= kLaser.sigma_m);
      // The same range, the laser's model: its hit is at least as likely occupied.
      const double z = (ray.end_o - ray.origin_o).norm();
      beyond_laser = beyond_laser || z > kLaser.z_max_m;
      RC_ASSERT(*inverse_sensor_probability(ray.model, z, z) <= *inverse_sensor_probability(laser_beyond_reach, z, z) + 1e-15);
    }
    RC_CLASSIFY(beyond_laser, "points beyond the laser's reach");
    integrate_point_rays(map, r.rays, FreeMarkingRule::plain());
    RC_ASSERT(all_finite(map.tree()));
  });
}

TEST_CASE("with approach C a point ray that ends just behind a laser-occupied cell leaves it, plain lowers it",
          "[ALG-fused-integration][ERR-4.19][analytic]") {
  // Two laser hits make the cell [5, 5.5) × [0, 0.5)² occupied (log-odds 2·l(0.8)). A point ray ends in
  // [6, 6.5), one free cell behind it: approach C(4) (th_free = 2) keeps the occupied cell; plain
  // applies the model there, p_free = 0.4 (the hit is 0.95 m and 30 σ away).
  const octomap::OcTreeKey key = octomap::OcTree(0.5).coordToKey(5.25, 0.25, 0.25);
  const InverseSensorModel point = approximated_point_model(kLaser, 0.03, 0.5 * kLaser.eta, 30.0);
  const double l08 = std::log(0.8 / 0.2), l04 = std::log(0.4 / 0.6);
  for (const bool plain : {false, true}) {
    OccupancyMap map(0.5, true);
    for (int k = 0; k < 2; ++k)
      map.integrate_ray(Vec3(0, 0.25, 0.25), Vec3(5.25, 0.25, 0.25), kLaser, FreeMarkingRule::approach_c(approach_c_preset(4)));
    REQUIRE(map.tree().search(key)->getLogOdds() == Approx(2 * l08).epsilon(1e-6));
    integrate_point_rays(map, {PointRay{Vec3(0, 0.25, 0.25), Vec3(6.2, 0.25, 0.25), point, 0, 0}},
                         plain ? FreeMarkingRule::plain() : FusionModelParameters{}.point_rule);
    CHECK(map.tree().search(key)->getLogOdds() == Approx(plain ? 2 * l08 + l04 : 2 * l08).epsilon(1e-6));
  }
}

TEST_CASE("a point ray running far beyond a laser-occupied cell lowers it with approach C, not with keep",
          "[ALG-fused-integration][ERR-4.19][analytic]") {
  // As above, but the point ray ends in [8, 8.5): five free cells behind the occupied one, more than
  // th_free = 2, so approach C(4) applies p_free = 0.4 there; keep drops that update and still adds the
  // ray's own hit at its end.
  const octomap::OcTree grid(0.5);
  const octomap::OcTreeKey key = grid.coordToKey(5.25, 0.25, 0.25), end = grid.coordToKey(8.25, 0.25, 0.25);
  const InverseSensorModel point = approximated_point_model(kLaser, 0.03, 0.5 * kLaser.eta, 30.0);
  const double l08 = std::log(0.8 / 0.2), l04 = std::log(0.4 / 0.6);
  for (const bool keep : {false, true}) {
    OccupancyMap map(0.5, true);
    for (int k = 0; k < 2; ++k)
      map.integrate_ray(Vec3(0, 0.25, 0.25), Vec3(5.25, 0.25, 0.25), kLaser, FreeMarkingRule::approach_c(approach_c_preset(4)));
    const FreeMarkingRule rule =
        keep ? FreeMarkingRule::approach_c_keeping_occupied(approach_c_preset(4)) : FreeMarkingRule::approach_c(approach_c_preset(4));
    integrate_point_rays(map, {PointRay{Vec3(0, 0.25, 0.25), Vec3(8.2, 0.25, 0.25), point, 0, 0}}, rule);
    CHECK(map.tree().search(key)->getLogOdds() == Approx(keep ? 2 * l08 : 2 * l08 + l04).epsilon(1e-6));
    REQUIRE(map.tree().search(end) != nullptr);
    CHECK(map.tree().search(end)->getLogOdds() > 0.0f);
  }
}

TEST_CASE("the map's sampling step is the cell seen at the laser's reach", "[ALG-fused-integration][ERR-4.20][analytic]") {
  CHECK(map_sampling_step_rad(0.5, 30.0) == 0.5 / 30.0);
  CHECK_THROWS_WITH(map_sampling_step_rad(0.0, 30.0), Catch::Contains("resolution_m"));
  CHECK_THROWS_WITH(map_sampling_step_rad(0.5, -1.0), Catch::Contains("laser_reach_m"));
  // Z_max,F = ∞ is no reach to sample for (ERR-4.22): d_m/∞ would be a step of 0.
  CHECK_THROWS_WITH(map_sampling_step_rad(0.5, INFINITY), Catch::Contains("laser_reach_m"));
}

TEST_CASE("at that step neighbouring grid rays are at most one cell apart out to the laser's reach",
          "[ALG-fused-integration][ERR-4.20][property]") {
  rc::prop("random cells, ranges and grid indices", [] {
    const double d_m = *test::uniform(0.05, 2.0), z_max = *test::uniform(5, 80);
    const double step = map_sampling_step_rad(d_m, z_max);
    const int i = *rc::gen::inRange(-40, 40), j = *rc::gen::inRange(-40, 40);
    const Vec3 a = grid_direction_c(i * step, j * step);
    RC_ASSERT(z_max * (grid_direction_c((i + 1) * step, j * step) - a).norm() <= d_m * (1 + 1e-12));
    RC_ASSERT(z_max * (grid_direction_c(i * step, (j + 1) * step) - a).norm() <= d_m * (1 + 1e-12));
  });
}

namespace {

// A dataset of scans on a wall and camera frames between them, standing still at o = b = c.
struct StillDataset {
  dataset::Dataset data;
  std::vector<ScanRays> scans;
  NavigationHistory navigation{{NavigationSolution{}}};
};

StillDataset still_dataset(int scans, int frames, double depth_m) {
  StillDataset d;
  d.data.manifest.camera = scene_camera();
  for (int k = 0; k < scans; ++k) d.scans.push_back(scan_on(k, 0.5 + 0.05 * k, [&](double) { return depth_m; }));
  for (int k = 0; k < frames; ++k) d.data.frames.push_back(dataset::CameraFrame{k, 0.1 * k + 0.05, {}});
  return d;
}

octomap::OcTree laser_only_map(const std::vector<ScanRays>& scans) {
  FreeMarkingMapper mapper(0.5, approach_preset("C4"), kLaser);
  for (const ScanRays& scan : scans) mapper.add_scan(scan);
  return mapper.tree();
}

FusedMapStatistics fused_map(const StillDataset& d, const FrameImageSource& image_of, FreeMarkingMapper& mapper,
                             const ExposureObserver& observer = {}) {
  const DatasetFusionInputs inputs{d.data, d.scans, d.navigation, {}, snapshot_parameters_for(kLaser), LaserBufferParameters{}};
  return fuse_dataset_into_map(inputs, FusedMapParameters{kLaser, coarse(0.02)}, image_of, mapper, FusionObservers{observer, {}});
}

// The band of the wall painted on a grey background, as the camera sees it.
cv::Mat painted_band() {
  cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(60));
  grey.rowRange(80, 400).setTo(180);
  return grey;
}

}  // namespace

TEST_CASE("without a camera frame, or with only unusable ones, the fused map is the laser-only map", "[ALG-fused-integration][property]") {
  rc::prop("random walls, scans and frames; black images", [] {
    const StillDataset d = still_dataset(*rc::gen::inRange(1, 12), *rc::gen::inRange(0, 12), *test::uniform(3, 35));
    FreeMarkingMapper mapper(0.5, approach_preset("C4"), kLaser);
    int observed = 0;
    const FusedMapStatistics s = fused_map(
        d, [](const dataset::CameraFrame&) { return cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)); }, mapper, [&](auto&&...) { ++observed; });
    RC_ASSERT(observed == static_cast<int>(d.data.frames.size()));
    RC_ASSERT(s.point_rays == 0);
    const long long unusable = s.exposures.count("unusable_image") > 0 ? s.exposures.at("unusable_image") : 0;
    RC_ASSERT(unusable == observed);
    RC_ASSERT(same_cells(mapper.tree(), laser_only_map(d.scans)));
  });
}

TEST_CASE("a painted wall seen between scans adds the band's cells to the laser's", "[ALG-fused-integration][analytic]") {
  // Five scans on the wall at 10 m (y = 0.5 … 0.7 m), frames after each: the band spans y ≈ −3.2 … 3.2 m,
  // so cells of the wall plane the laser never hit become occupied.
  const StillDataset d = still_dataset(5, 5, 10.0);
  FreeMarkingMapper mapper(0.5, approach_preset("C4"), kLaser);
  const FusedMapStatistics s = fused_map(
      d, [](const dataset::CameraFrame&) { return painted_band(); }, mapper);
  CHECK(s.exposures.at("made") == 5);
  CHECK(s.point_rays > 0);
  const auto added = occupied_only_in(mapper.tree(), laser_only_map(d.scans));
  long long on_wall = 0, elsewhere = 0;
  for (auto it = added->begin_leafs(); it != added->end_leafs(); ++it) {
    (std::abs(it.getZ() - 10.0) <= 0.5 ? on_wall : elsewhere) += 1;
  }
  CHECK(on_wall > 20);
  CHECK(elsewhere == 0);
  CHECK(all_finite(mapper.tree()));
}

// A point ray beyond the OcTree's edge is no reason to stop the fused map's run, which would then end
// with no dataset, frame or count. At 1 mm the tree reaches ±32.767 m.
TEST_CASE("a point ray with an end outside the OcTree is left out and counted", "[ALG-fused-integration][analytic]") {
  OccupancyMap map(0.001, true, kLaser.p_unknown);
  InverseSensorModel model = kLaser;
  const std::vector<PointRay> rays{PointRay{Vec3::Zero(), Vec3(0.5, 0.0, 0.0), model, kLaser.eta, kLaser.eta},
                                   PointRay{Vec3::Zero(), Vec3(0.0, 32.8, 0.0), model, kLaser.eta, kLaser.eta},
                                   PointRay{Vec3(0.0, 0.0, -40.0), Vec3(0.5, 0.0, 0.0), model, kLaser.eta, kLaser.eta}};
  CHECK(integrate_point_rays(map, rays, FreeMarkingRule::plain()) == 2);
  // The ray inside went in: its end cell is occupied.
  const octomap::OcTreeNode* end = map.tree().search(0.5, 0.0, 0.0);
  REQUIRE(end != nullptr);
  CHECK(end->getOccupancy() > 0.5);
  // Exactly at the edge's last whole cell, 32 766.5 cells out, the ray is inside.
  CHECK(lies_inside_tree(Vec3(32.7665, 0.0, 0.0), 0.001));
  CHECK_FALSE(lies_inside_tree(Vec3(0.0, 0.0, -32.767), 0.001));
}
