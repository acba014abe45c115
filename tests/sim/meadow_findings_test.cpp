// The meadow as it was flown (docs/simulator.md): a ground that is neither a plane nor on a cell
// boundary, a laser whose outliers are the physical ones, and a camera whose frames after §4.3.1's chain
// show what the print's Figs. 4.28-4.29 show. Each check fails for meadow-v1.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "fovx/edges/preprocessing.hpp"
#include "fovx/geometry/pose_extrapolation.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/sensors/camera_model.hpp"
#include "fovx/sim/camera_simulator.hpp"
#include "fovx/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;

const fs::path kScenarios = FOVX_SOURCE_DIR "/fixtures/scenarios";

// The share of the flight's ground (north −5 … 45 m, east −15 … 15 m) within 2 cm of a boundary of the
// 0.5 m tree (z = k·0.5), and the relief's range over it.
struct GroundHeights {
  double near_boundary_share = 0.0;
  double range_m = 0.0;
};

GroundHeights ground_heights(const sim::GroundPlane& g) {
  int near = 0, total = 0;
  double lo = 1e9, hi = -1e9;
  for (double n = -5.0; n <= 45.0; n += 0.25) {
    for (double e = -15.0; e <= 15.0; e += 0.25) {
      const double z = sim::ground_down_at(g, n, e);
      lo = std::min(lo, z);
      hi = std::max(hi, z);
      near += std::abs(z / 0.5 - std::round(z / 0.5)) * 0.5 < 0.02;
      ++total;
    }
  }
  return GroundHeights{static_cast<double>(near) / total, hi - lo};
}

// One exposure of a scenario at its k-th exposure time, with the true poses, and its edges after §4.3.1.
struct EdgeFrame {
  sim::RenderedExposure exposure;
  cv::Mat edges;  ///< half resolution (the pyramid level), 0/255
  Mat4 T_o_from_c;
  Mat4 T_o_from_l;
};

EdgeFrame edge_frame(const sim::Scenario& s, std::size_t k) {
  const double t = sim::exposure_times(s).at(k);
  const Mat4 T_o_from_b = transform_o_from_b(sim::true_pose_at(s.trajectory, t));
  Rng rng(k + 1);
  EdgeFrame f{sim::render_exposure(s.scene, s.camera, s.camera_sim, sim::pixel_rays_c(s.camera), T_o_from_b * s.truth.T_b_from_c, rng),
              {},
              T_o_from_b * s.truth.T_b_from_c,
              T_o_from_b * s.truth.T_b_from_l()};
  f.edges = preprocess_camera_image(f.exposure.image).canny.edges;
  return f;
}

// Whether the half-resolution edge image has an edge within radius of the full-resolution pixel q.
bool edge_near(const cv::Mat& edges, const Vec2& q_px, int radius) {
  const int u = static_cast<int>(std::lround(q_px.x() / 2)), v = static_cast<int>(std::lround(q_px.y() / 2));
  for (int dv = -radius; dv <= radius; ++dv) {
    for (int du = -radius; du <= radius; ++du) {
      const int uu = u + du, vv = v + dv;
      if (uu >= 0 && vv >= 0 && uu < edges.cols && vv < edges.rows && edges.at<unsigned char>(vv, uu)) return true;
    }
  }
  return false;
}

// The share of the visible points of a world line from a_o to b_o with an edge near their pixel, or -1
// when too few are visible (fewer than 5 of 40 samples in the image and not occluded).
double edge_share_along(const EdgeFrame& f, const sim::Scenario& s, const Vec3& a_o, const Vec3& b_o) {
  const Mat4 T_c_from_o = inverse_transform(f.T_o_from_c);
  int visible = 0, with_edge = 0;
  for (int i = 0; i < 40; ++i) {
    const Vec3 p_o = a_o + (b_o - a_o) * (i + 0.5) / 40.0;
    const Vec3 p_c = T_c_from_o.topLeftCorner<3, 3>() * p_o + T_c_from_o.topRightCorner<3, 1>();
    const ImageProjection q = project_camera_frame_point(s.camera, p_c);
    if (q.status != ProjectionStatus::in_image) continue;
    const float range = f.exposure.range_m.at<float>(static_cast<int>(std::lround(q.q_px.y())), static_cast<int>(std::lround(q.q_px.x())));
    if (!(range > p_c.norm() - 0.2)) continue;  // hidden behind something nearer (or the sky, NaN)
    ++visible;
    with_edge += edge_near(f.edges, q.q_px, 2);
  }
  return visible < 5 ? -1.0 : static_cast<double>(with_edge) / visible;
}

// Of the columns where the laser's plane meets the ground in view, the share with no edge from 2 rows
// below that line down to the image border: there §4.4's downward search reaches the border.
double share_of_columns_free_below_the_laser_line(const EdgeFrame& f, const sim::Scenario& s) {
  const std::vector<Vec3> rays_c = sim::pixel_rays_c(s.camera);
  const Vec3 n_o = f.T_o_from_l.topLeftCorner<3, 3>().col(1);  // the scan plane is l's x-z plane
  const Vec3 t_o = f.T_o_from_l.topRightCorner<3, 1>();
  const Mat3 R_o_from_c = f.T_o_from_c.topLeftCorner<3, 3>();
  const Vec3 origin_o = f.T_o_from_c.topRightCorner<3, 1>();
  // Which side of the scan plane the ground seen at full-resolution pixel (2u, 2v) lies on (0: sky).
  const auto side = [&](int u, int v) {
    const float range = f.exposure.range_m.at<float>(2 * v, 2 * u);
    if (!std::isfinite(range)) return 0;
    const Vec3 p_o = origin_o + range * (R_o_from_c * rays_c[static_cast<std::size_t>(2 * v * s.camera.width_px + 2 * u)]);
    return n_o.dot(p_o - t_o) > 0.0 ? 1 : -1;
  };
  int columns = 0, free = 0;
  for (int u = 0; u < f.edges.cols; ++u) {
    const int bottom = f.edges.rows - 1, near_side = side(u, bottom);
    int line_row = -1;
    for (int v = bottom - 1; v >= 0 && line_row < 0; --v) {
      if (side(u, v) != near_side) line_row = v;
    }
    if (near_side == 0 || line_row < 0 || line_row + 2 > bottom) continue;
    ++columns;
    bool edge = false;
    for (int v = line_row + 2; v <= bottom; ++v) edge = edge || f.edges.at<unsigned char>(v, u) != 0;
    free += !edge;
  }
  REQUIRE(columns > f.edges.cols / 2);
  return static_cast<double>(free) / columns;
}

// The share of columns whose transition from sky to ground (the first surface from the top) has an edge
// within 2 rows.
double share_of_horizon_with_edges(const EdgeFrame& f) {
  int columns = 0, with_edge = 0;
  for (int u = 0; u < f.edges.cols; ++u) {
    for (int v = 1; v < f.edges.rows; ++v) {
      if (!std::isfinite(f.exposure.range_m.at<float>(2 * v, 2 * u))) continue;
      ++columns;
      with_edge += edge_near(f.edges, Vec2(2.0 * u, 2.0 * v), 2);
      break;
    }
  }
  REQUIRE(columns > f.edges.cols / 2);
  return static_cast<double>(with_edge) / columns;
}

}  // namespace

TEST_CASE("the meadow's ground has a relief and lies off the tree's cell boundaries", "[sim][finding]") {
  const sim::Scenario s = sim::load_scenario(kScenarios / "meadow.json");
  REQUIRE(s.scene.grounds.size() == 1);
  const GroundHeights h = ground_heights(s.scene.grounds.front());
  CHECK(h.range_m > 0.1);              // a mown meadow's centimetres to decimetres, not a plane
  CHECK(h.near_boundary_share < 0.1);  // meadow-v1: all of it on z = 0
}

TEST_CASE("the meadow's laser readings are the physical ones: no uniform random or short readings on open ground", "[sim][finding]") {
  // The first second of the flight sees only grass (the posts stand 20 m ahead, the laser's line 11.5 m).
  sim::SimulationOptions options;
  options.max_scans = 40;
  const sim::Scenario s = sim::prepared_scenario(sim::load_scenario(kScenarios / "meadow.json"), options);
  long long readings = 0, outliers = 0;
  for (const sim::SimulatedScan& scan : sim::simulate_scans(s, 2)) {
    for (std::size_t i = 0; i < scan.readings.size(); ++i) {
      const double r = scan.readings[i].range_m, truth = scan.true_ranges_m[i];
      if (!std::isfinite(r) || !std::isfinite(truth)) continue;
      ++readings;
      // 30 σ of the range noise: a footprint on a gentle relief, never a random range.
      outliers += std::abs(r - truth) > 0.3;
    }
  }
  REQUIRE(readings > 5000);
  // meadow-v1 draws 1 % of its readings short or at random, about 100 of these.
  CHECK(outliers <= readings / 1000);
}

TEST_CASE(
    "the meadow's camera after §4.3.1's chain shows what Figs. 4.28-4.29 show: edges on the posts, the "
    "tape and the horizon, and below the laser line most columns reach the image border",
    "[sim][finding]") {
  // §4.6.2: the Canny image "hebt sowohl die Kanten zu den beiden aufgestellten Hindernissen als auch den
  // Übergang zwischen Boden und Himmel sehr gut hervor", the tape is highlighted too, and below the laser
  // projections the edges found lie "zum größten Teil auf dem Bildrand". The print shows one frame; here
  // every 30th of the flight's 485: the horizon, the posts and the tape in each, the flags' outer borders
  // in most views of them, and "most columns" in the median frame.
  const sim::Scenario s = sim::load_scenario(kScenarios / "meadow.json");
  const sim::GroundPlane& ground = s.scene.grounds.front();
  const auto on_ground = [&](double north_m, double east_m) { return Vec3(north_m, east_m, sim::ground_down_at(ground, north_m, east_m)); };
  std::vector<double> free_shares;
  int flag_views = 0, flag_views_with_edges = 0;
  for (std::size_t k = 15; k < sim::exposure_times(s).size(); k += 30) {
    CAPTURE(k);
    const EdgeFrame f = edge_frame(s, k);
    free_shares.push_back(share_of_columns_free_below_the_laser_line(f, s));
    CHECK(share_of_horizon_with_edges(f) > 0.8);
    for (const double east_m : {-2.0, 2.0}) {
      CAPTURE(east_m);
      const Vec3 base_o = on_ground(20.0, east_m);
      const double share = edge_share_along(f, s, base_o, base_o - Vec3(0, 0, 2.0));
      if (share >= 0.0) CHECK(share > 0.8);
    }
    // Each flag's outer border (the side away from its post: an edge within 2 px there is the flag's own).
    for (const sim::Patch& flag : s.scene.patches) {
      if (flag.on_ground) continue;
      const Vec3 outer = flag.half_u_o_m * (flag.center_o_m.y() < 0.0 ? -1.0 : 1.0);
      const double share = edge_share_along(f, s, flag.center_o_m + outer - flag.half_v_o_m, flag.center_o_m + outer + flag.half_v_o_m);
      if (share < 0.0) continue;
      ++flag_views;
      flag_views_with_edges += share > 0.5;
    }
    const double tape = edge_share_along(f, s, on_ground(6.0, 0.5), on_ground(24.0, 0.5));
    if (tape >= 0.0) CHECK(tape > 0.5);
  }
  REQUIRE(free_shares.size() == 16);
  CAPTURE(flag_views, flag_views_with_edges);
  CHECK(2 * flag_views_with_edges > flag_views);
  std::nth_element(free_shares.begin(), free_shares.begin() + 7, free_shares.end());  // the lower median
  CAPTURE(free_shares[7]);
  CHECK(free_shares[7] > 0.5);  // meadow's camera before natural vignetting: 0 in every frame
}
