// The approaches of §3.2.5 on small scenes: a grazed ground plane loses cells to unintended
// free-marking with plain insertion and keeps them with C; A reads out the maximum; B reinserts.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <sstream>
#include <tuple>

#include "fovx/map/free_marking_approaches.hpp"
#include "fovx/map/map_measures.hpp"
#include "fovx/map/occupancy.hpp"
#include "fovx/map/ray_update.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

namespace {

using namespace fovx;

// A sensor 1.5 m above flat ground, moving north by 0.1 m per scan; each scan's beams meet the ground
// 4 to 12 m ahead, grazing it. The ground lies at down = 0.2 m, inside the cell layer [0, 0.5) m, so
// that a ray crosses cells of that layer — holding other rays' hits — before it reaches its own.
std::vector<ScanRays> grazing_scans(int count, std::vector<Vec3>& hits) {
  std::vector<ScanRays> scans;
  for (int k = 0; k < count; ++k) {
    ScanRays scan;
    const Vec3 origin(0.1 * k, 0.0, -1.5);
    for (int b = 0; b < 40; ++b) {
      const Vec3 hit(origin.x() + 4.0 + 0.2 * b, 0.05 * (b % 7) - 0.15, 0.2);
      scan.rays.push_back(LaserRay{origin, hit});
      hits.push_back(hit);
    }
    scans.push_back(scan);
  }
  return scans;
}

// Meadow's goal post in miniature (docs/validation.md): a post of r = 5 cm, 2 m tall, in the middle of
// a 0.125 m cell (and so inside one 0.5 m column), seen by a sensor 6 m above the ground that approaches
// from 16.5 m to 11 m while its scan line climbs the post from 0.05 m to 1.95 m. Each scan's 15 beams,
// 6.5 cm apart at the post (0.25° at 15 m), cross the post's plane at the scan's height: the middle one
// ends on the post, the others pass beside it and end on the ground behind, more than th_free = 2 cells
// further for every crossing above about 0.4 m.
struct PostScene {
  Vec3 axis_o{20.3125, -2.1875, 0.0};
  double radius_m = 0.05, height_m = 2.0, sensor_down_m = -6.0;
};

std::vector<ScanRays> post_scans(const PostScene& post) {
  std::vector<ScanRays> scans;
  const int count = 39;
  for (int k = 0; k < count; ++k) {
    const double up_m = 0.05 + 0.05 * k, distance_m = 16.5 - 5.5 * k / (count - 1);
    const Vec3 origin(post.axis_o.x() - distance_m, 0.0, post.sensor_down_m);
    ScanRays scan;
    for (int j = -7; j <= 7; ++j) {
      const Vec3 crossing(post.axis_o.x(), post.axis_o.y() + 0.065 * j, -up_m);
      const bool on_post = std::abs(crossing.y() - post.axis_o.y()) <= post.radius_m;
      // Beyond the post the beam runs on to the ground (down = 0).
      const Vec3 end = on_post ? crossing : origin + (crossing - origin) * (-origin.z() / (crossing.z() - origin.z()));
      scan.rays.push_back(LaserRay{origin, end});
    }
    scans.push_back(scan);
  }
  return scans;
}

// The post's 0.5 m cells above the ground's layer: 0.5 to 2 m up.
int occupied_post_cells(const octomap::OcTree& map, const PostScene& post) {
  int occupied = 0;
  for (double up_m = 0.75; up_m < post.height_m; up_m += 0.5) {
    const octomap::OcTreeNode* node = map.search(post.axis_o.x(), post.axis_o.y(), -up_m);
    occupied += node != nullptr && map.isNodeOccupied(node);
  }
  return occupied;
}

FreeMarkingMapper mapped(const std::string& preset, const std::vector<ScanRays>& scans) {
  FreeMarkingMapper mapper(0.5, approach_preset(preset), inverse_model_presets::laser_hit_p08());
  for (const auto& s : scans) mapper.add_scan(s);
  return mapper;
}

}  // namespace

TEST_CASE("a grazed ground keeps its cells with approach C and loses them with plain insertion", "[map][analytic]") {
  std::vector<Vec3> hits;
  const auto scans = grazing_scans(30, hits);
  const auto plain = mapped("plain", scans), c4 = mapped("C4", scans);
  const HoleCounts plain_holes = hole_counts(*plain.map_at_resolution(), hits);
  const HoleCounts c4_holes = hole_counts(*c4.map_at_resolution(), hits);
  INFO("plain: " << plain_holes.holes << " holes, C4: " << c4_holes.holes << " of " << plain_holes.surface_cells);
  CHECK(plain_holes.holes > plain_holes.surface_cells / 4);
  CHECK(c4_holes.holes < plain_holes.holes / 2);
  CHECK(c4.statistics().cell_updates < plain.statistics().cell_updates);
}

TEST_CASE("approach C with zero tolerances builds the plain map", "[map][analytic]") {
  std::vector<Vec3> hits;
  const auto scans = grazing_scans(10, hits);
  ApproachParameters zero = approach_preset("C1");
  zero.c_tolerances = FreeMarkingTolerances{0, 0};
  FreeMarkingMapper c(0.5, zero, inverse_model_presets::laser_hit_p08());
  for (const auto& s : scans) c.add_scan(s);
  const auto plain = mapped("plain", scans);
  CHECK(c.statistics().cell_updates == plain.statistics().cell_updates);
  std::size_t compared = 0;
  for (auto it = plain.tree().begin_leafs(), end = plain.tree().end_leafs(); it != end; ++it, ++compared) {
    const octomap::OcTreeNode* other = c.tree().search(it.getKey());
    REQUIRE(other != nullptr);
    CHECK(other->getLogOdds() == it->getLogOdds());
  }
  CHECK(compared == c.tree().getNumLeafNodes());
}

TEST_CASE("approach A's presets insert one and two levels finer and read out at the map's resolution", "[ERR-3.3][analytic]") {
  CHECK(approach_preset("A2").a_extra_levels == 1);
  CHECK(approach_preset("A3").a_extra_levels == 2);
  std::vector<Vec3> hits;
  const auto scans = grazing_scans(5, hits);
  const auto a3 = mapped("A3", scans);
  CHECK(a3.tree().getResolution() == 0.125);
  const auto map = a3.map_at_resolution();
  CHECK(map->getResolution() == 0.5);
  // Each coarse cell carries the maximum log-odds of the fine cells inside it (EQ-2.63).
  int checked = 0;
  for (auto it = map->begin_leafs(), end = map->end_leafs(); it != end && checked < 200; ++it, ++checked) {
    float maximum = -1e9f;
    bool any = false;
    const auto c = it.getCoordinate();
    for (float x = 0; x < 4; ++x) {
      for (float y = 0; y < 4; ++y) {
        for (float z = 0; z < 4; ++z) {
          const octomap::point3d fine = c + octomap::point3d(-0.1875f + 0.125f * x, -0.1875f + 0.125f * y, -0.1875f + 0.125f * z);
          if (const auto* node = a3.tree().search(fine)) {
            maximum = std::max(maximum, node->getLogOdds());
            any = true;
          }
        }
      }
    }
    REQUIRE(any);
    CHECK(it->getLogOdds() == fovx::test::near_exact(maximum));
  }
  CHECK(checked > 10);
}

TEST_CASE("a thin post in a coarse cell is freed by C4 as printed and kept by A3", "[map][analytic]") {
  const PostScene post;
  const auto scans = post_scans(post);
  const auto c4 = mapped("C4", scans), a3 = mapped("A3", scans);
  const int c4_kept = occupied_post_cells(*c4.map_at_resolution(), post);
  const int a3_kept = occupied_post_cells(*a3.map_at_resolution(), post);
  INFO("of the post's 3 cells above the ground layer: C4 keeps " << c4_kept << ", A3 " << a3_kept);
  // In 0.5 m cells one hit a scan meets six passing beams that end beyond th_free: C(4) applies their
  // free updates. At 0.125 m the passing beams mostly miss the post's column, and A reads out the
  // maximum of the fine cells (EQ-2.63).
  CHECK(c4_kept <= 1);
  CHECK(a3_kept == 3);
}

// What §3.2.2 says B does, written out: after each scan, plain insertion of the last j scans' points, all
// from the newest scan's origin. B's map must be that map, byte for byte (counting updates alone, as this
// test did, let a B that reinserted from each point's own origin pass).
TEST_CASE("approach B reinserts the last j scans' points from the newest scan's origin", "[map][analytic]") {
  std::vector<Vec3> hits;
  const auto scans = grazing_scans(30, hits);
  for (const std::string preset : {"B1", "B2"}) {
    const int j = approach_preset(preset).b_buffered_scans;  // B1 holds 20 of the 30 scans, B2 all
    FreeMarkingMapper b(0.5, approach_preset(preset), inverse_model_presets::laser_hit_p08());
    FreeMarkingMapper written_out(0.5, approach_preset("plain"), inverse_model_presets::laser_hit_p08());
    for (std::size_t k = 0; k < scans.size(); ++k) {
      b.add_scan(scans[k]);
      const Vec3 newest_origin = scans[k].rays[scans[k].rays.size() / 2].origin_o;
      ScanRays buffer;
      for (std::size_t m = k + 1 > static_cast<std::size_t>(j) ? k + 1 - static_cast<std::size_t>(j) : 0; m <= k; ++m) {
        for (const LaserRay& ray : scans[m].rays) buffer.rays.push_back(LaserRay{newest_origin, ray.end_o});
      }
      written_out.add_scan(buffer);
    }
    INFO("preset " << preset);
    CHECK(b.statistics().cell_updates == written_out.statistics().cell_updates);
    std::ostringstream b_bytes, written_out_bytes;
    b.map_at_resolution()->writeBinaryConst(b_bytes);
    written_out.map_at_resolution()->writeBinaryConst(written_out_bytes);
    CHECK(b_bytes.str() == written_out_bytes.str());
  }
  CHECK(approach_preset("B4").b_buffered_scans == 80);
}

// The cells the rays of one scan cross or end in, each once, and the updates of all its rays.
struct ScanCells {
  std::set<std::tuple<int, int, int>> distinct;
  long long updates = 0;
};

ScanCells cells_of(const ScanRays& scan) {
  ScanCells cells;
  for (const LaserRay& ray : scan.rays) {
    for (const CellUpdate& u : ray_update(ray.origin_o, ray.end_o, 0.5, inverse_model_presets::laser_hit_p08())) {
      cells.distinct.insert({u.key.x(), u.key.y(), u.key.z()});
      ++cells.updates;
    }
  }
  return cells;
}

// One update per cell and scan: the count is that of the scan's distinct cells, scan by scan, and plain
// insertion writes every ray's updates (fewer updates than plain alone would pass a rule that drops any one).
TEST_CASE("Andert's per-scan grid updates every cell once per scan", "[map][analytic]") {
  std::vector<Vec3> hits;
  const auto scans = grazing_scans(3, hits);
  FreeMarkingMapper andert(0.5, approach_preset("andert"), inverse_model_presets::laser_hit_p08());
  FreeMarkingMapper plain(0.5, approach_preset("plain"), inverse_model_presets::laser_hit_p08());
  for (const ScanRays& scan : scans) {
    const long long andert_before = andert.statistics().cell_updates, plain_before = plain.statistics().cell_updates;
    andert.add_scan(scan);
    plain.add_scan(scan);
    const ScanCells cells = cells_of(scan);
    // The grazing rays share cells, so the two counts differ and the check can tell the rules apart.
    REQUIRE(cells.distinct.size() < static_cast<std::size_t>(cells.updates));
    CHECK(andert.statistics().cell_updates - andert_before == static_cast<long long>(cells.distinct.size()));
    CHECK(plain.statistics().cell_updates - plain_before == cells.updates);
  }
  CHECK(test::rejected_argument([] { approach_preset("D1"); }) == "preset");
}

TEST_CASE("whatever the approach, only finite log-odds enter the tree", "[map][property]") {
  rc::prop("random rays, some beyond the range", [] {
    const auto names = approach_preset_names();
    const std::string preset = names[static_cast<std::size_t>(*rc::gen::inRange(0, static_cast<int>(names.size())))];
    // Without clamping: OctoMap's clamping would turn an infinite update into a finite value.
    FreeMarkingMapper mapper(0.5, approach_preset(preset), inverse_model_presets::laser_hit_p08(), /*clamping=*/false);
    for (int k = 0; k < 3; ++k) {
      ScanRays scan;
      for (int b = 0; b < 5; ++b) {
        const Vec3 origin = *test::vec3_in(-2, 2);
        scan.rays.push_back(LaserRay{origin, *test::vec3_in(-40, 40)});
      }
      mapper.add_scan(scan);
    }
    const auto map = mapper.map_at_resolution();
    for (auto it = map->begin_leafs(), end = map->end_leafs(); it != end; ++it) RC_ASSERT(std::isfinite(it->getLogOdds()));
  });
}
