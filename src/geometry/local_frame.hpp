#pragma once
// spec: ALG-ned-from-geodetic, ALG-geodetic-from-ned, ALG-ned-flat-earth (spec/2.2-frames.md)
// The local world frame o: North-East-Down, tangent to the WGS84 ellipsoid at a chosen origin.

#include "fovx/geometry/types.hpp"

namespace fovx {

/// A WGS84 geodetic position.
struct Geodetic {
  double lat_deg = 0.0;  ///< latitude, [−90, 90]
  double lon_deg = 0.0;  ///< longitude, [−180, 180]
  double h_m = 0.0;      ///< height above the ellipsoid
};

/// Exact NED coordinates of point in the frame o anchored at origin (GeographicLib::LocalCartesian).
/// spec: ALG-ned-from-geodetic
Vec3 ned_from_geodetic(const Geodetic& origin, const Geodetic& point);

/// Exact inverse of ned_from_geodetic.
/// spec: ALG-geodetic-from-ned
Geodetic geodetic_from_ned(const Geodetic& origin, const Vec3& ned_m);

/// The flat-earth model the dissertation assumes for o: north = Δφ·(M+h0), east = Δλ·cos φ0·(N+h0),
/// down = −Δh, with M and N the WGS84 radii of curvature at the origin (ERR-2.8).
/// spec: ALG-ned-flat-earth
Vec3 ned_from_geodetic_flat_earth(const Geodetic& origin, const Geodetic& point);

/// Where flat_earth_error_bound_m holds (spec/2.2-frames.md, ALG-ned-flat-earth).
struct FlatEarthBoundDomain {
  static constexpr double max_abs_origin_lat_deg = 85.0;
  static constexpr double max_horizontal_distance_m = 100e3;
  static constexpr double max_abs_height_difference_m = 1000.0;
};

/// Upper bound of |flat − exact| for a point at horizontal distance d and height difference Δh from an
/// origin at latitude φ0: 1.25·(d²·(1+|tan φ0|)/(2·R_min) + |Δh|·d/R_min) + 1 µm. Outside
/// FlatEarthBoundDomain an InvalidArgument names the offending argument.
/// spec: ALG-ned-flat-earth
double flat_earth_error_bound_m(double origin_lat_deg, double horizontal_distance_m, double height_difference_m);

}  // namespace fovx
