// spec: ALG-pseudo-measurements, ERR-4.13
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <tuple>

#include "fovx/fusion/pseudo_measurements.hpp"
#include "fovx/sensors/laser_beam.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::uniform;

namespace {

// The UTM-30LX's divergence seen by the half-resolution camera of Table 4.2 (f = 580 px / 2).
SpotProjection utm_in_edge_image() { return SpotProjection{0.0044, 290.0, 320, 240}; }

}  // namespace

TEST_CASE("a spot covers the columns whose centres its image covers, by hand", "[ALG-pseudo-measurements][analytic]") {
  // Straight ahead (z_c = r): ρ = 290·tan(0.0022) = 0.638 px about q_u = 10.45: columns 10 and 11 (9.81 … 11.09).
  const auto seeds = column_seeds({TailPoint{Vec2(10.45, 50.2), 12.0, 12.0}}, utm_in_edge_image());
  REQUIRE(seeds.size() == 2);
  CHECK(seeds[0].pixel == Pixel{10, 50});
  CHECK(seeds[0].real);
  CHECK(seeds[1].pixel == Pixel{11, 50});
  CHECK_FALSE(seeds[1].real);
  CHECK(seeds[1].range_m == 12.0);
  // Seen obliquely (z_c = r/3) the spot's image is three times wider: ρ = 1.91 px, columns 9 … 12.
  CHECK(column_seeds({TailPoint{Vec2(10.8, 50.2), 12.0, 4.0}}, utm_in_edge_image()).size() == 4);
  // At the image's border the spot is cut; a point outside gives nothing.
  CHECK(column_seeds({TailPoint{Vec2(0.2, 5.0), 5.0, 5.0}}, utm_in_edge_image()).size() == 1);
  CHECK(column_seeds({TailPoint{Vec2(-3.0, 5.0), 5.0, 5.0}}, utm_in_edge_image()).empty());
  using fovx::test::rejected_argument;
  CHECK(rejected_argument([] { column_seeds({TailPoint{Vec2(1, 1), 0.0, 1.0}}, utm_in_edge_image()); }) == "tail[0].range_m");
  CHECK(rejected_argument([] { column_seeds({}, SpotProjection{0.0044, 290.0, 0, 240}); }) == "width_px");
  CHECK(rejected_argument([] { column_seeds({TailPoint{Vec2(1, NAN), 5.0, 5.0}}, utm_in_edge_image()); }) == "tail[0].q_px");
}

TEST_CASE("two seeds in one column would put an edge in U and in D, so the nearer one is kept", "[ERR-4.13][analytic]") {
  // Column 20 holds a pole at 6 m (row 100) and the ground behind it at 9 m (row 140), with an edge at
  // row 120 between them: searched from both, row 120 would be D of the pole and U of the ground.
  cv::Mat edges(240, 320, CV_8U, cv::Scalar(0));
  edges.at<unsigned char>(120, 20) = 255;
  const ColumnSearchResult from_pole = column_search(edges, {{20, 100}});
  const ColumnSearchResult from_ground = column_search(edges, {{20, 140}});
  CHECK(from_pole.D.front() == from_ground.U.front());
  CHECK(fovx::test::rejected_argument([&] { column_search(edges, {{20, 100}, {20, 140}}); }) == "seeds[1]");
  const auto seeds = column_seeds({TailPoint{Vec2(20.0, 140.0), 9.0, 9.0}, TailPoint{Vec2(20.0, 100.0), 6.0, 6.0}},
                                  SpotProjection{0.0044, 290.0, 320, 240});
  REQUIRE(seeds.size() == 1);
  CHECK(seeds[0].pixel == Pixel{20, 100});
  CHECK(seeds[0].range_m == 6.0);
}

TEST_CASE("one seed per column, the nearest, and neighbouring beams leave no column out", "[ALG-pseudo-measurements][property]") {
  rc::prop("a projected scan of beams 0.25° apart", [] {
    const SpotProjection spot = utm_in_edge_image();
    std::vector<TailPoint> tail;
    const double step_px = 290.0 * std::tan(0.25 * 3.14159265358979 / 180.0);
    const double start = *uniform(5, 20), v0 = *uniform(20, 200);
    for (int k = 0; k < 100; ++k) {
      const double r = *uniform(3, 30);
      tail.push_back(TailPoint{Vec2(start + k * step_px, v0 + *uniform(-2, 2)), r, r * *uniform(0.9, 1.0)});
    }
    const std::vector<Seed> seeds = column_seeds(tail, spot);
    for (std::size_t i = 1; i < seeds.size(); ++i) RC_ASSERT(seeds[i - 1].pixel.u < seeds[i].pixel.u);
    // No column between the first and the last beam is left without a seed (γ ≥ the beams' spacing).
    RC_ASSERT(seeds.back().pixel.u - seeds.front().pixel.u + 1 == static_cast<int>(seeds.size()));
    // Each seed is the nearest of the points whose spots cover its column.
    for (const Seed& s : seeds) {
      for (const TailPoint& p : tail) {
        const double rho = spot.focal_length_px * beam_diameter_far_field_m(spot.divergence_full_angle_rad, p.range_m) / (2.0 * p.z_c_m);
        const bool covers = std::abs(s.pixel.u - p.q_px.x()) <= rho || std::floor(p.q_px.x() + 0.5) == s.pixel.u;
        if (covers) RC_ASSERT(s.range_m <= p.range_m);
      }
    }
  });
}

namespace {

// The per-column definition of §4.4.2 and ERR-4.13, column by column: every spot that covers the column
// (its own pixel, or |u − q_u| ≤ ρ in its row) offers its range; the nearest wins, then the upper row, then
// the real measurement.
std::vector<Seed> seeds_by_definition(const std::vector<TailPoint>& tail, const SpotProjection& spot) {
  std::vector<Seed> seeds;
  for (int u = 0; u < spot.width_px; ++u) {
    std::optional<Seed> best;
    for (const TailPoint& p : tail) {
      const auto pixel = edge_pixel(p.q_px, spot.width_px, spot.height_px);
      if (!pixel) continue;
      const double rho = spot.focal_length_px * beam_diameter_far_field_m(spot.divergence_full_angle_rad, p.range_m) / (2.0 * p.z_c_m);
      const bool real = pixel->u == u;
      if (!real && !(std::abs(u - p.q_px.x()) <= rho)) continue;
      const Seed offer{Pixel{u, pixel->v}, p.range_m, real};
      const auto key = [](const Seed& s) { return std::make_tuple(s.range_m, s.pixel.v, !s.real); };
      if (!best || key(offer) < key(*best)) best = offer;
    }
    if (best) seeds.push_back(*best);
  }
  return seeds;
}

}  // namespace

TEST_CASE("each column keeps the nearest of all spots that reach it, ties included, however wide the spots",
          "[ALG-pseudo-measurements][ERR-4.13][property]") {
  rc::prop("spots from a pixel wide to wider than the image, ranges and rows that tie", [] {
    const SpotProjection spot{*rc::gen::element(0.0044, 0.05, 1.0), 290.0, *rc::gen::inRange(1, 80), *rc::gen::inRange(1, 6)};
    const std::vector<double> ranges{*uniform(1, 30), *uniform(1, 30), 1e9};
    std::vector<TailPoint> tail;
    const int count = *rc::gen::inRange(0, 25);
    for (int k = 0; k < count; ++k) {
      const double r = *rc::gen::elementOf(ranges);
      const Vec2 q(*uniform(-2, spot.width_px + 2), *rc::gen::element(0.2, 1.4, 2.0) * spot.height_px / 2.0);
      tail.push_back(TailPoint{q, r, r * *rc::gen::element(1.0, 0.1, 1e-3)});
    }
    const std::vector<Seed> got = column_seeds(tail, spot), expected = seeds_by_definition(tail, spot);
    RC_ASSERT(got.size() == expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      RC_ASSERT(got[i].pixel == expected[i].pixel);
      RC_ASSERT(got[i].range_m == expected[i].range_m);
      RC_ASSERT(got[i].real == expected[i].real);
    }
  });
}
