// spec: ALG-laser-buffer, ALG-segment-points, ALG-plane-merging, ALG-polygon-backprojection
// The whole snapshot of §4.4 on scenes whose answer is known: a wall and the edge of a box, seen by the
// camera and by two scans of the laser, noise-free.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/fusion/snapshot.hpp"
#include "support/cameras.hpp"
#include "support/geometry_generators.hpp"
#include "support/tolerances.hpp"
#include "support/wall_scene.hpp"

using namespace fovx;
using fovx::test::band_edges;
using fovx::test::box_corner;
using fovx::test::max_abs_difference;
using fovx::test::scan_on;
using fovx::test::wall;

namespace {

constexpr double kF = 500.0;

Camera scene_camera() { return test::pinhole_camera(640, 480, kF); }

Snapshot snapshot_of(const std::vector<ScanRays>& scans, const cv::Mat& edges, const Transform<frame::c, frame::o>& T_c_from_o = {}) {
  std::vector<const ScanRays*> buffer;
  for (const ScanRays& s : scans) buffer.push_back(&s);
  SnapshotParameters parameters;
  parameters.merge.sigma_l_m = 0.03;
  parameters.merge.threshold_m2 = 0.03 * 0.03;
  return make_snapshot(edges, buffer, T_c_from_o, scene_camera(), parameters);
}

// Where the ray through the full-resolution pixel q meets the wall z = 10.
Vec3 on_wall(const Vec2& q_full_px) { return Vec3((q_full_px.x() - 319.5) / kF * 10.0, (q_full_px.y() - 239.5) / kF * 10.0, 10.0); }

}  // namespace

TEST_CASE("a painted wall seen by two scans gives the wall's plane and the band's polygon exactly",
          "[ALG-segment-points][ALG-polygon-backprojection][analytic]") {
  const std::vector<ScanRays> scans{scan_on(0, 1.0, wall), scan_on(1, 0.5, wall)};  // the tail is the upper one
  const Snapshot s = snapshot_of(scans, band_edges());
  REQUIRE(s.status == SnapshotStatus::made);
  CHECK(s.segmentation.axis.axis == SearchAxis::columns);
  REQUIRE(s.approximation.segments.size() == 1);
  REQUIRE(s.approximation.planes.size() == 1);
  const SnapshotPlane& plane = s.approximation.planes.front();
  CHECK(max_abs_difference(plane.plane.normal, Vec3(0, 0, -1)) < 1e-12);
  CHECK(plane.plane.centroid.z() == Approx(10.0).epsilon(1e-14));
  CHECK(plane.variance_m2 == Approx(0.0).margin(1e-20));
  CHECK(plane.components.count == static_cast<int>(s.projected.buffer.size()));  // both scans lie inside the band
  const SnapshotSegment& segment = s.approximation.segments.front();
  // The trapezoid spans the seed columns between the band's edges; its corners land on the wall.
  CHECK(segment.corners_px[0].y() == fovx::test::near_exact(40.0));
  CHECK(segment.corners_px[2].y() == fovx::test::near_exact(200.0));
  for (std::size_t k = 0; k < 4; ++k) {
    const PolygonCorner& c = segment.polygon.corners[k];
    CHECK(c.status == CornerStatus::valid);
    CHECK(max_abs_difference(c.p_c, on_wall(2.0 * segment.corners_px[k])) < 1e-9);
  }
}

TEST_CASE("the edge of a box gives two segments, one plane per face", "[ALG-segment-points][ALG-plane-merging][analytic]") {
  // x = 0 projects onto the edge-image column 159.75, i.e. column 160, where the box's corner is an edge.
  const std::vector<ScanRays> scans{scan_on(0, 1.0, box_corner), scan_on(1, 0.5, box_corner)};
  const Snapshot s = snapshot_of(scans, band_edges(160));
  REQUIRE(s.status == SnapshotStatus::made);
  CHECK(s.segmentation.search.seeds_on_edges == 1);
  REQUIRE(s.approximation.segments.size() == 2);
  REQUIRE(s.approximation.planes.size() == 2);
  const Vec3 left = -Vec3(0.5, 0, 1).normalized(), right = -Vec3(-0.5, 0, 1).normalized();  // z = 10 ∓ 0.5x
  CHECK(max_abs_difference(s.approximation.planes[0].plane.normal, left) < 1e-9);
  CHECK(max_abs_difference(s.approximation.planes[1].plane.normal, right) < 1e-9);
  for (const SnapshotSegment& segment : s.approximation.segments) {
    for (const int i : segment.points) {
      const double x = s.projected.buffer[static_cast<std::size_t>(i)].p_c.x();
      CHECK((segment.plane == 0 ? x < 0 : x > 0));
    }
  }
}

TEST_CASE("one scan alone gives segments but never a plane", "[ALG-plane-merging][property]") {
  rc::prop("a single scan on a random wall", [] {
    const double depth = *test::uniform(4, 25), height = *test::uniform(-1, 1);
    const std::vector<ScanRays> scans{scan_on(0, height, [&](double) { return depth; })};
    const Snapshot s = snapshot_of(scans, band_edges());
    RC_ASSERT(s.approximation.planes.empty());
    RC_ASSERT(s.approximation.merge.ambiguous == static_cast<int>(s.approximation.segments.size()));
  });
}

TEST_CASE("moving the whole scene and trajectory rigidly changes no plane in c", "[ALG-laser-buffer][ALG-segment-points][property]") {
  rc::prop("random rigid motions of o", [] {
    const auto T_n_from_o = Transform<frame::o, frame::o>::from_matrix(*test::any_rigid_transform(), "T");
    std::vector<ScanRays> scans{scan_on(0, 1.0, box_corner), scan_on(1, 0.5, box_corner)};
    const Snapshot reference = snapshot_of(scans, band_edges(160));
    for (ScanRays& scan : scans) {
      for (LaserRay& ray : scan.rays) ray.end_o = T_n_from_o * ray.end_o;
    }
    const Snapshot moved = snapshot_of(scans, band_edges(160), Transform<frame::c, frame::o>() * T_n_from_o.inverse());
    RC_ASSERT(moved.approximation.planes.size() == reference.approximation.planes.size());
    for (std::size_t k = 0; k < moved.approximation.planes.size(); ++k) {
      RC_ASSERT(max_abs_difference(moved.approximation.planes[k].plane.normal, reference.approximation.planes[k].plane.normal) < 1e-9);
      RC_ASSERT(max_abs_difference(moved.approximation.planes[k].plane.centroid, reference.approximation.planes[k].plane.centroid) < 1e-8);
    }
  });
}

TEST_CASE("no scan, a tail behind the camera and a wall seen edge-on give counted outcomes, never a bad polygon", "[fusion][analytic]") {
  CHECK(snapshot_of({}, band_edges()).status == SnapshotStatus::no_scan);
  const Snapshot behind = snapshot_of({scan_on(0, 1.0, [](double) { return -10.0; })}, band_edges());
  CHECK(behind.status == SnapshotStatus::tail_too_short);
  CHECK(behind.projected.behind_camera == static_cast<int>(scan_on(0, 1.0, wall).rays.size()));
  // Two scans on a floor 1.5 m below the camera, seen at 2.9–3.5° below the axis: the band's rows above
  // the horizon meet the floor behind the camera, the rows close to it at grazing incidence.
  const auto floor = [](double) { return 0.0; };
  std::vector<ScanRays> scans{scan_on(0, 1.5, floor), scan_on(1, 1.5, floor)};
  for (ScanRays& scan : scans) {
    for (LaserRay& ray : scan.rays) ray.end_o = Vec3(ray.end_o.x(), 1.5, 25.0 + 5.0 * scan.scan);
  }
  const Snapshot s = snapshot_of(scans, band_edges());
  REQUIRE(s.status == SnapshotStatus::made);
  CHECK(s.approximation.corners_behind > 0);
  for (const SnapshotSegment& segment : s.approximation.segments) {
    for (const PolygonCorner& c : segment.polygon.corners) {
      if (c.status == CornerStatus::valid) CHECK(c.p_c.allFinite());
    }
  }
}
