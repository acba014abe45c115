// spec: ALG-ned-from-geodetic, ALG-geodetic-from-ned, ALG-ned-flat-earth, ERR-2.8
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/geometry/local_frame.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

namespace {

constexpr double kA = 6378137.0;            // WGS84 semi-major axis
constexpr double kF = 1.0 / 298.257223563;  // WGS84 flattening
constexpr double kE2 = kF * (2.0 - kF);

// Earth-centred coordinates written out from the textbook formula, independent of GeographicLib.
Vec3 ecef_of(const Geodetic& g) {
  const double lat = g.lat_deg * fovx::test::kPi / 180.0, lon = g.lon_deg * fovx::test::kPi / 180.0;
  const double n = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
  return Vec3((n + g.h_m) * std::cos(lat) * std::cos(lon), (n + g.h_m) * std::cos(lat) * std::sin(lon),
              (n * (1.0 - kE2) + g.h_m) * std::sin(lat));
}

rc::Gen<Geodetic> geodetic_near(const Geodetic& origin, double max_offset_deg) {
  return rc::gen::apply(
      [origin](double dlat, double dlon, double h) {
        return Geodetic{std::clamp(origin.lat_deg + dlat, -90.0, 90.0), std::remainder(origin.lon_deg + dlon, 360.0), h};
      },
      fovx::test::uniform(-max_offset_deg, max_offset_deg), fovx::test::uniform(-max_offset_deg, max_offset_deg),
      fovx::test::uniform(-500, 5000));
}

rc::Gen<Geodetic> any_origin() {
  return rc::gen::apply(
      [](double lat, double lon, double h) {
        return Geodetic{lat, lon, h};
      },
      fovx::test::uniform(-89, 89), fovx::test::uniform(-180, 180), fovx::test::uniform(-100, 3000));
}

}  // namespace

TEST_CASE("NED of hand-derived points", "[ALG-ned-from-geodetic][analytic]") {
  const Geodetic origin{0, 0, 0};
  CHECK(max_abs_difference(ned_from_geodetic(origin, origin), Vec3::Zero()) < 1e-9);
  // 100 m straight above the origin: 100 m up, i.e. down = −100.
  CHECK(max_abs_difference(ned_from_geodetic({52, 10, 80}, {52, 10, 180}), Vec3(0, 0, -100)) < 1e-8);
  // On the equator at 90° E: ECEF (0, a, 0) against the origin (a, 0, 0); at (0°, 0°) north = z, east = y,
  // down = −x, so NED = (0, a, a).
  CHECK(max_abs_difference(ned_from_geodetic(origin, {0, 90, 0}), Vec3(0, kA, kA)) < 1e-6);
  CHECK_THROWS_AS(ned_from_geodetic(origin, {90.5, 0, 0}), InvalidArgument);
}

TEST_CASE("geodetic position of hand-derived NED offsets", "[ALG-geodetic-from-ned][analytic]") {
  const Geodetic g = geodetic_from_ned({0, 0, 0}, Vec3(0, kA, kA));
  CHECK(g.lat_deg == Approx(0).margin(1e-12));
  CHECK(g.lon_deg == Approx(90).epsilon(1e-14));
  CHECK(g.h_m == Approx(0).margin(1e-6));
  try {
    geodetic_from_ned({-91, 0, 0}, Vec3::Zero());
    FAIL("no exception");
  } catch (const InvalidArgument& e) {
    CHECK(e.argument() == "lat0_deg");
  }
}

TEST_CASE("NED is a rigid image of ECEF and its inverse returns the point", "[ALG-ned-from-geodetic][ALG-geodetic-from-ned][property]") {
  rc::prop("|ned(p) - ned(q)| = |ecef(p) - ecef(q)|, geodetic(ned(p)) = p", [] {
    const Geodetic origin = *any_origin();
    const Geodetic p = *geodetic_near(origin, 1.0), q = *geodetic_near(origin, 1.0);
    const Vec3 ned_p = ned_from_geodetic(origin, p), ned_q = ned_from_geodetic(origin, q);
    RC_ASSERT(std::abs((ned_p - ned_q).norm() - (ecef_of(p) - ecef_of(q)).norm()) < 1e-6);
    RC_ASSERT(std::abs((ned_p).norm() - (ecef_of(p) - ecef_of(origin)).norm()) < 1e-6);
    const Geodetic back = geodetic_from_ned(origin, ned_p);
    RC_ASSERT(std::abs(back.lat_deg - p.lat_deg) < 1e-10);
    RC_ASSERT(std::abs(std::remainder(back.lon_deg - p.lon_deg, 360.0)) * std::cos(p.lat_deg * fovx::test::kPi / 180) < 1e-10);
    RC_ASSERT(std::abs(back.h_m - p.h_m) < 1e-6);
  });
}

TEST_CASE("flat-earth NED of hand-derived points", "[ALG-ned-flat-earth][analytic]") {
  const Geodetic origin{0, 0, 0};
  CHECK(ned_from_geodetic_flat_earth(origin, origin) == Vec3::Zero());
  // At the equator the meridian radius is a(1 − e²); 0.001° north is that radius times 0.001·π/180.
  const Vec3 north = ned_from_geodetic_flat_earth(origin, {0.001, 0, 10});
  CHECK(north.x() == Approx(kA * (1 - kE2) * 0.001 * fovx::test::kPi / 180).epsilon(1e-14));
  CHECK(north.y() == 0.0);
  CHECK(north.z() == -10.0);
  // Across the antimeridian the longitude difference is folded: 179.999° → −179.999° is 0.002° east.
  const Vec3 east = ned_from_geodetic_flat_earth({0, 179.999, 0}, {0, -179.999, 0});
  CHECK(east.y() == Approx(kA * 0.002 * fovx::test::kPi / 180).epsilon(1e-9));
}

TEST_CASE("the flat-earth error stays within the stated bound", "[ALG-ned-flat-earth][property]") {
  rc::prop("|flat - exact| <= flat_earth_error_bound_m(lat0, d, dh) in the bound's domain", [] {
    const Geodetic origin{*fovx::test::uniform(-85, 85), *fovx::test::uniform(-180, 180), *fovx::test::uniform(-100, 3000)};
    const Vec3 horizontal_offset_ned(*fovx::test::uniform(-70e3, 70e3), *fovx::test::uniform(-70e3, 70e3), 0.0);
    const double height_difference_m = *fovx::test::uniform(-1000, 1000);
    Geodetic p = geodetic_from_ned(origin, horizontal_offset_ned);
    p.h_m = origin.h_m + height_difference_m;
    const Vec3 exact = ned_from_geodetic(origin, p);
    const Vec3 flat = ned_from_geodetic_flat_earth(origin, p);
    const double d = std::hypot(exact.x(), exact.y());
    RC_PRE(d <= FlatEarthBoundDomain::max_horizontal_distance_m);
    RC_ASSERT((flat - exact).norm() <= flat_earth_error_bound_m(origin.lat_deg, d, height_difference_m));
  });
}

TEST_CASE("the flat earth misses the curvature drop that the exact NED frame shows", "[ERR-2.8][analytic]") {
  // 10 km east of 52° N on the ellipsoid: the tangent plane is d²/(2N) ≈ 7.8 m above the surface.
  const Geodetic origin{52, 10, 0};
  const Geodetic p = geodetic_from_ned(origin, Vec3(0, 10e3, 0));
  const Geodetic on_surface{p.lat_deg, p.lon_deg, 0.0};
  CHECK(ned_from_geodetic(origin, on_surface).z() == Approx(10e3 * 10e3 / (2 * 6.39e6)).epsilon(0.01));
  CHECK(ned_from_geodetic_flat_earth(origin, on_surface).z() == 0.0);
  CHECK_THROWS_AS(flat_earth_error_bound_m(86, 1e3, 0), InvalidArgument);
  CHECK_THROWS_AS(flat_earth_error_bound_m(50, 2e5, 0), InvalidArgument);
}
