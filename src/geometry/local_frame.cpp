#include "fovx/geometry/local_frame.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <numbers>

#include "fovx/core/require.hpp"

namespace fovx {
namespace {

void require_geodetic(const Geodetic& g, const char* lat, const char* lon, const char* h) {
  require_in_range(g.lat_deg, -90.0, 90.0, lat);
  require_in_range(g.lon_deg, -180.0, 180.0, lon);
  require_finite(g.h_m, h);
}

GeographicLib::LocalCartesian local_cartesian_at(const Geodetic& origin) {
  require_geodetic(origin, "lat0_deg", "lon0_deg", "h0_m");
  return GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.h_m, GeographicLib::Geocentric::WGS84());
}

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// Longitude difference folded into [−180°, 180°) so that points across the antimeridian stay close.
double longitude_difference_deg(double lon_deg, double lon0_deg) { return std::remainder(lon_deg - lon0_deg, 360.0); }

}  // namespace

Vec3 ned_from_geodetic(const Geodetic& origin, const Geodetic& point) {
  const GeographicLib::LocalCartesian frame = local_cartesian_at(origin);
  require_geodetic(point, "lat_deg", "lon_deg", "h_m");
  double east = 0, north = 0, up = 0;
  frame.Forward(point.lat_deg, point.lon_deg, point.h_m, east, north, up);
  return Vec3(north, east, -up);
}

Geodetic geodetic_from_ned(const Geodetic& origin, const Vec3& ned_m) {
  const GeographicLib::LocalCartesian frame = local_cartesian_at(origin);
  require_finite(ned_m, "ned_m");
  Geodetic point;
  frame.Reverse(ned_m.y(), ned_m.x(), -ned_m.z(), point.lat_deg, point.lon_deg, point.h_m);
  return point;
}

Vec3 ned_from_geodetic_flat_earth(const Geodetic& origin, const Geodetic& point) {
  require_geodetic(origin, "lat0_deg", "lon0_deg", "h0_m");
  require_geodetic(point, "lat_deg", "lon_deg", "h_m");
  const GeographicLib::Geocentric& wgs84 = GeographicLib::Geocentric::WGS84();
  const double a = wgs84.EquatorialRadius(), f = wgs84.Flattening();
  const double e2 = f * (2.0 - f);
  const double lat0 = radians(origin.lat_deg);
  const double w = std::sqrt(1.0 - e2 * std::sin(lat0) * std::sin(lat0));
  const double meridian_radius_m = a * (1.0 - e2) / (w * w * w);
  const double prime_vertical_radius_m = a / w;
  return Vec3(radians(point.lat_deg - origin.lat_deg) * (meridian_radius_m + origin.h_m),
              radians(longitude_difference_deg(point.lon_deg, origin.lon_deg)) * std::cos(lat0) * (prime_vertical_radius_m + origin.h_m),
              -(point.h_m - origin.h_m));
}

double flat_earth_error_bound_m(double origin_lat_deg, double horizontal_distance_m, double height_difference_m) {
  using D = FlatEarthBoundDomain;
  require_in_range(origin_lat_deg, -D::max_abs_origin_lat_deg, D::max_abs_origin_lat_deg, "origin_lat_deg");
  require_in_range(horizontal_distance_m, 0.0, D::max_horizontal_distance_m, "horizontal_distance_m");
  require_in_range(height_difference_m, -D::max_abs_height_difference_m, D::max_abs_height_difference_m, "height_difference_m");
  const GeographicLib::Geocentric& wgs84 = GeographicLib::Geocentric::WGS84();
  const double f = wgs84.Flattening();
  const double smallest_radius_m = wgs84.EquatorialRadius() * (1.0 - f * (2.0 - f));
  const double d = horizontal_distance_m;
  const double curvature_m = d * d * (1.0 + std::abs(std::tan(radians(origin_lat_deg)))) / (2.0 * smallest_radius_m);
  const double height_scale_m = std::abs(height_difference_m) * d / smallest_radius_m;
  return 1.25 * (curvature_m + height_scale_m) + 1e-6;
}

}  // namespace fovx
