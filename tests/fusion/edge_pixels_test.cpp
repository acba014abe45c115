// spec: ALG-edge-pixel, ALG-search-axis, ALG-column-search
// The first steps of §4.4.1: projected points as pixels, the search axis, the column search.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/fusion/edge_pixels.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;
using fovx::test::kPi;
using fovx::test::uniform;

namespace {

cv::Mat edge_image(int width, int height, const std::vector<Pixel>& edges) {
  cv::Mat image(height, width, CV_8U, cv::Scalar(0));
  for (const Pixel& p : edges) image.at<unsigned char>(p.v, p.u) = 255;
  return image;
}

std::vector<Vec2> points_along(const Vec2& start, const Vec2& direction, int count) {
  std::vector<Vec2> points;
  for (int k = 0; k < count; ++k) points.push_back(start + k * direction);
  return points;
}

}  // namespace

TEST_CASE("projected points become the pixels whose centres are nearest, by hand", "[ALG-edge-pixel][analytic]") {
  CHECK(edge_pixel(Vec2(0.49, 0.5), 640, 480) == Pixel{0, 1});
  CHECK(edge_pixel(Vec2(-0.5, 0.0), 640, 480) == Pixel{0, 0});  // the pixel's left edge belongs to it
  CHECK_FALSE(edge_pixel(Vec2(-0.51, 0.0), 640, 480));
  CHECK(edge_pixel(Vec2(639.49, 479.49), 640, 480) == Pixel{639, 479});
  CHECK_FALSE(edge_pixel(Vec2(639.5, 0.0), 640, 480));
  CHECK_FALSE(edge_pixel(Vec2(NAN, 3.0), 640, 480));
}

TEST_CASE("an image of no pixels is rejected by its size, one pixel is an image", "[ALG-edge-pixel][bad-input]") {
  // Without the check, a width of 0 or −1 answered "outside" for every point: an impossible image taken
  // for an empty field of view.
  CHECK(edge_pixel(Vec2(0.0, 0.0), 1, 1) == Pixel{0, 0});
  CHECK(fovx::test::rejected_argument([] { edge_pixel(Vec2(0.0, 0.0), 0, 480); }) == "width_px");
  CHECK(fovx::test::rejected_argument([] { edge_pixel(Vec2(0.0, 0.0), -1, 480); }) == "width_px");
  CHECK(fovx::test::rejected_argument([] { edge_pixel(Vec2(0.0, 0.0), 640, 0); }) == "height_px");
}

TEST_CASE("every point of a pixel's area discretises to that pixel", "[ALG-edge-pixel][property]") {
  rc::prop("pixel centre plus an offset in [−½, ½)", [] {
    const int u = *rc::gen::inRange(0, 320), v = *rc::gen::inRange(0, 240);
    const Vec2 q(u + *uniform(-0.5, 0.4999), v + *uniform(-0.5, 0.4999));
    RC_ASSERT(edge_pixel(q, 320, 240) == (Pixel{u, v}));
  });
}

TEST_CASE("the search runs along the image axis farther from the projected scan, by hand", "[ALG-search-axis][analytic]") {
  const auto flat = search_axis(points_along(Vec2(10, 100), Vec2(2, 1), 20));  // 26.6° to u: search columns
  REQUIRE(flat);
  CHECK(flat->axis == SearchAxis::columns);
  CHECK(flat->beta_rad == fovx::test::near_exact(std::atan(0.5)));
  const auto steep = search_axis(points_along(Vec2(10, 10), Vec2(1, -2), 20));  // 63.4° to u: search rows
  REQUIRE(steep);
  CHECK(steep->axis == SearchAxis::rows);
  CHECK(steep->beta_rad == fovx::test::near_exact(std::atan(2.0)));
  CHECK(search_axis(points_along(Vec2(0, 5), Vec2(1, 0), 3))->beta_rad == Approx(0.0).margin(1e-12));
  CHECK_FALSE(search_axis({Vec2(3, 4)}));
  CHECK_FALSE(search_axis({Vec2(3, 4), Vec2(3, 4)}));
  // A bad tail point by its index in tail_px, not as the principal components' points.
  CHECK(fovx::test::rejected_argument([] { search_axis({Vec2(3, 4), Vec2(NAN, 5), Vec2(6, 7)}); }) == "tail_px[1]");
}

TEST_CASE("the axis follows the scan's direction and not its order or position", "[ALG-search-axis][property]") {
  rc::prop("a noisy projected line at angle θ", [] {
    const double theta = *uniform(0.0, 3.14159);
    RC_PRE(std::abs(std::abs(std::cos(theta)) - std::abs(std::sin(theta))) > 0.05);  // away from the 45° tie
    const Vec2 d(std::cos(theta), std::sin(theta));
    std::vector<Vec2> points = points_along(Vec2(*uniform(0, 300), *uniform(0, 300)), 3.0 * d, 30);
    for (Vec2& p : points) p += Vec2(*uniform(-0.3, 0.3), *uniform(-0.3, 0.3));
    const auto choice = search_axis(points);
    RC_ASSERT(choice.has_value());
    RC_ASSERT((choice->axis == SearchAxis::columns) == (std::abs(d.x()) > std::abs(d.y())));
    std::vector<Vec2> reversed(points.rbegin(), points.rend());
    for (Vec2& p : reversed) p += Vec2(17, -5);
    RC_ASSERT(search_axis(reversed)->axis == choice->axis);
    RC_ASSERT(choice->beta_rad >= 0.0 && choice->beta_rad <= 1.5708);
  });
}

TEST_CASE("the axis of a scan scaled by any power of two is the scan's axis", "[ALG-search-axis][property]") {
  rc::prop("a noisy projected line, scaled by 2^-1000 to 2^1000", [] {
    const double theta = *uniform(0.0, 3.14159);
    RC_PRE(std::abs(std::abs(std::cos(theta)) - std::abs(std::sin(theta))) > 0.05);
    std::vector<Vec2> points = points_along(Vec2(*uniform(0, 300), *uniform(0, 300)), 3.0 * Vec2(std::cos(theta), std::sin(theta)), 20);
    for (Vec2& p : points) p += Vec2(*uniform(-0.3, 0.3), *uniform(-0.3, 0.3));
    const int exponent = *rc::gen::inRange(-1000, 1000);
    std::vector<Vec2> scaled = points;
    for (Vec2& p : scaled) p = Vec2(std::ldexp(p.x(), exponent), std::ldexp(p.y(), exponent));
    const auto choice = search_axis(points), scaled_choice = search_axis(scaled);
    RC_ASSERT(scaled_choice.has_value());
    RC_ASSERT(scaled_choice->axis == choice->axis);
    RC_ASSERT(std::abs(scaled_choice->beta_rad - choice->beta_rad) <= 1e-12);
  });
}

TEST_CASE("two distinct points of any magnitude have an axis, by hand", "[ALG-search-axis][analytic]") {
  // 2e200 apart (the scatter overflowed), 1e-200 apart (it vanished), and 1e-200 apart at 1e6.
  const auto far = search_axis({Vec2(1e200, 0), Vec2(-1e200, 2e200)});  // direction (−2, 2)·1e200: the tie
  REQUIRE(far);
  CHECK(far->axis == SearchAxis::columns);
  CHECK(far->beta_rad == Approx(kPi / 4).margin(1e-12));
  const auto near = search_axis({Vec2(0, 1e-200), Vec2(3e-200, 0)});  // direction (3, −1)
  REQUIRE(near);
  CHECK(near->axis == SearchAxis::columns);
  CHECK(near->beta_rad == Approx(std::atan(1.0 / 3.0)).margin(1e-12));
  const auto offset = search_axis({Vec2(1e6, 0), Vec2(1e6, 1e-200)});
  REQUIRE(offset);
  CHECK(offset->axis == SearchAxis::rows);
  CHECK(offset->beta_rad == Approx(kPi / 2).margin(1e-12));
}

TEST_CASE("the nearest edges above and below each seed, the border where there is none, by hand", "[ALG-column-search][analytic]") {
  // 5 × 7: column 1 has edges at v = 1 and 5, column 2 one at v = 4, column 3 one at v = 3.
  const cv::Mat edges = edge_image(5, 7, {{1, 1}, {1, 5}, {2, 4}, {3, 3}});
  const ColumnSearchResult r = column_search(edges, {{3, 3}, {1, 3}, {2, 2}});
  CHECK(r.U == std::vector<BoundaryPixel>{{1, 1, false}, {2, 0, true}});
  CHECK(r.D == std::vector<BoundaryPixel>{{1, 5, false}, {2, 4, false}});
  CHECK(r.seeds_on_edges == 1);  // (3, 3) is an edge pixel itself
  const ColumnSearchResult bottom = column_search(edges, {{0, 6}});
  CHECK(bottom.U == std::vector<BoundaryPixel>{{0, 0, true}});
  CHECK(bottom.D == std::vector<BoundaryPixel>{{0, 6, true}});  // a seed on the last row is its own border
  using fovx::test::rejected_argument;
  CHECK(rejected_argument([&] { column_search(edges, {{1, 2}, {1, 4}}); }) == "seeds[1]");
  CHECK(rejected_argument([&] { column_search(edges, {{3, 1}, {0, 2}, {3, 4}}); }) == "seeds[2]");  // by its given index
  CHECK(rejected_argument([&] { column_search(edges, {{0, 1}, {5, 2}}); }) == "seeds[1]");
  CHECK(rejected_argument([&] { column_search(cv::Mat(7, 5, CV_32F, cv::Scalar(0)), {}); }) == "edges");
}

TEST_CASE("U and D bound the seeds' columns at the nearest edges, disjoint and sorted", "[ALG-column-search][property]") {
  rc::prop("random edge images and one seed per chosen column", [] {
    const int width = *rc::gen::inRange(1, 30), height = *rc::gen::inRange(1, 30);
    std::vector<Pixel> edge_pixels, seeds;
    for (int k = *rc::gen::inRange(0, 80); k > 0; --k) {
      edge_pixels.push_back({*rc::gen::inRange(0, width), *rc::gen::inRange(0, height)});
    }
    for (int u = 0; u < width; ++u) {
      if (*rc::gen::arbitrary<bool>()) seeds.push_back({u, *rc::gen::inRange(0, height)});
    }
    const cv::Mat edges = edge_image(width, height, edge_pixels);
    const auto edge = [&](int u, int v) { return edges.at<unsigned char>(v, u) != 0; };
    const ColumnSearchResult r = column_search(edges, seeds);
    RC_ASSERT(r.U.size() == r.D.size());
    RC_ASSERT(r.U.size() + static_cast<std::size_t>(r.seeds_on_edges) == seeds.size());
    for (std::size_t i = 0; i < r.U.size(); ++i) {
      const BoundaryPixel& up = r.U[i];
      const BoundaryPixel& down = r.D[i];
      RC_ASSERT(up.u == down.u);
      // RC_ASSERT decomposes its expression and evaluates both sides of ||: decide first.
      const bool sorted = i == 0 || r.U[i - 1].u < up.u;
      RC_ASSERT(sorted);
      const Pixel seed = *std::find_if(seeds.begin(), seeds.end(), [&](const Pixel& s) { return s.u == up.u; });
      RC_ASSERT(!edge(seed.u, seed.v));
      const bool up_ok = up.border ? up.v == 0 : (edge(up.u, up.v) && up.v < seed.v);
      const bool down_ok = down.border ? down.v == height - 1 : (edge(down.u, down.v) && down.v > seed.v);
      RC_ASSERT(up_ok);
      RC_ASSERT(down_ok);
      for (int v = up.border ? 0 : up.v + 1; v < seed.v; ++v) RC_ASSERT(!edge(seed.u, v));
      for (int v = seed.v + 1; v < (down.border ? height : down.v); ++v) RC_ASSERT(!edge(seed.u, v));
      const bool disjoint = !(up.u == down.u && up.v == down.v) || height == 1;
      RC_ASSERT(disjoint);
    }
  });
}
