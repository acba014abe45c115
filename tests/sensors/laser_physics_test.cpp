// spec: EQ-2.14 … EQ-2.19, EQ-2.21, ALG-far-field-range, ALG-line-scanner-point, ERR-2.9, ERR-2.10, ERR-2.11
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/sensors/intensity.hpp"
#include "fovx/sensors/laser_beam.hpp"
#include "fovx/sensors/scan_geometry.hpp"
#include "fovx/sensors/time_of_flight.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::kPi;
using fovx::test::max_abs_difference;
using fovx::test::rejected_argument;
using fovx::test::uniform;

TEST_CASE("Gaussian beam radius at the waist and at the Rayleigh range", "[EQ-2.14][analytic]") {
  const double w0 = 1e-3, lambda = 905e-9;
  const double rayleigh = kPi * w0 * w0 / lambda;  // 3.4713 m
  CHECK(beam_radius_gaussian_m(w0, lambda, 0.0) == w0);
  CHECK(beam_radius_gaussian_m(w0, lambda, rayleigh) == Approx(w0 * std::sqrt(2.0)).epsilon(1e-14));
  CHECK(beam_radius_gaussian_m(w0, lambda, 3 * rayleigh) == Approx(w0 * std::sqrt(10.0)).epsilon(1e-14));
  CHECK(rejected_argument([] { beam_radius_gaussian_m(0.0, 905e-9, 1.0); }) == "waist_radius_m");
  CHECK(rejected_argument([] { beam_radius_gaussian_m(1e-3, 905e-9, -1.0); }) == "range_m");
}

TEST_CASE("the Gaussian beam widens monotonically and its far field approaches the asymptote", "[EQ-2.14][property]") {
  rc::prop("w(Z) >= w0, increasing, and w(Z) -> Z·λ/(π w0) from above", [] {
    const double w0 = *uniform(1e-4, 5e-3), lambda = *uniform(400e-9, 1600e-9);
    const double z1 = *uniform(0, 100), z2 = z1 + *uniform(1e-3, 100);
    const double w1 = beam_radius_gaussian_m(w0, lambda, z1), w2 = beam_radius_gaussian_m(w0, lambda, z2);
    RC_ASSERT(w1 >= w0);
    RC_ASSERT(w2 > w1);
    RC_ASSERT(w2 >= z2 * lambda / (kPi * w0));
  });
}

TEST_CASE("far-field diameter by hand", "[EQ-2.15][analytic]") {
  // γ = 2·atan(0.01): the diameter at 30 m is 2·30·0.01 = 0.6 m.
  CHECK(beam_diameter_far_field_m(2 * std::atan(0.01), 30.0) == Approx(0.6).epsilon(1e-14));
  CHECK(beam_diameter_far_field_m(0.5 * kPi, 2.0) == Approx(4.0).epsilon(1e-14));
  CHECK(rejected_argument([] { beam_diameter_far_field_m(kPi, 1.0); }) == "divergence_full_angle_rad");
}

TEST_CASE("the far-field diameter grows linearly with range", "[EQ-2.15][property]") {
  rc::prop("d(aZ) = a·d(Z)", [] {
    const double gamma = *uniform(1e-4, 0.5), z = *uniform(0, 50), a = *uniform(0, 10);
    RC_ASSERT(std::abs(beam_diameter_far_field_m(gamma, a * z) - a * beam_diameter_far_field_m(gamma, z)) < 1e-12 * (1 + a * z));
  });
}

TEST_CASE("the far-field range of a 1 % tolerance is about seven Rayleigh ranges", "[ALG-far-field-range][analytic]") {
  const double w0 = 1e-3, lambda = 905e-9, rayleigh = kPi * w0 * w0 / lambda;
  // (1 − 0.01)/√(1 − 0.99²) = 0.99/√0.0199 = 7.0179…
  CHECK(far_field_range_m(w0, lambda, 0.01) / rayleigh == Approx(0.99 / std::sqrt(0.0199)).epsilon(1e-13));
  CHECK(divergence_full_angle_rad(w0, lambda) == Approx(2 * std::atan(lambda / (kPi * w0))).epsilon(1e-15));
}

TEST_CASE("beyond the far-field range eq. 2.15 is within the tolerance of eq. 2.14", "[ALG-far-field-range][ERR-2.9][property]") {
  rc::prop("|d_far(Z) − 2w(Z)| <= eps·2w(Z) exactly from far_field_range_m on, and not before", [] {
    const double w0 = *uniform(1e-4, 5e-3), lambda = *uniform(400e-9, 1600e-9), eps = *uniform(1e-4, 0.2);
    const double z_far = far_field_range_m(w0, lambda, eps);
    const double gamma = divergence_full_angle_rad(w0, lambda);
    auto relative_error = [&](double z) {
      const double gaussian_diameter = 2 * beam_radius_gaussian_m(w0, lambda, z);
      return std::abs(beam_diameter_far_field_m(gamma, z) - gaussian_diameter) / gaussian_diameter;
    };
    RC_ASSERT(relative_error(z_far * (1 + *uniform(1e-6, 10))) <= eps);
    RC_ASSERT(relative_error(z_far * (1 - *uniform(1e-3, 0.99))) > eps);
  });
}

TEST_CASE("time of flight and range by hand", "[EQ-2.16][EQ-2.17][analytic]") {
  CHECK(time_of_flight_s(1.0, 1.0 + 2e-7) == Approx(2e-7).epsilon(1e-9));
  // 200 ns there and back: 0.5·2e-7·299792458 = 29.9792458 m.
  CHECK(range_from_time_of_flight_m(2e-7) == Approx(29.9792458).epsilon(1e-15));
  CHECK(time_of_flight_from_range_s(29.9792458) == Approx(2e-7).epsilon(1e-15));
  CHECK(rejected_argument([] { time_of_flight_s(1.0, 0.5); }) == "t_detect_s");
  CHECK(rejected_argument([] { range_from_time_of_flight_m(-1e-9); }) == "time_of_flight_s");
}

TEST_CASE("range and time of flight are inverse, and ranges add like times", "[EQ-2.16][EQ-2.17][property]") {
  rc::prop("Z(Δt(Z)) = Z; Z(Δt1 + Δt2) = Z(Δt1) + Z(Δt2)", [] {
    const double z = *uniform(0, 100), t1 = *uniform(0, 1e-6), t2 = *uniform(0, 1e-6);
    RC_ASSERT(std::abs(range_from_time_of_flight_m(time_of_flight_from_range_s(z)) - z) < 1e-12 * (1 + z));
    RC_ASSERT(std::abs(range_from_time_of_flight_m(t1 + t2) - range_from_time_of_flight_m(t1) - range_from_time_of_flight_m(t2)) < 1e-12);
    const double t0 = *uniform(-10, 10);
    RC_ASSERT(std::abs(time_of_flight_s(t0, t0 + t1) - t1) < 1e-14);
  });
}

TEST_CASE("intensity by hand and the domain of its inputs", "[EQ-2.18][ERR-2.10][analytic]") {
  // White paper at 2 m, 60° incidence, scale 100: 100·0.8·0.5/4 = 10.
  CHECK(received_intensity({100.0, remission::matt_white_paper, kPi / 3, 2.0}) == Approx(10.0).epsilon(1e-14));
  // Table 2.1 lists remissions above 1; they are accepted (ERR-2.10), negative ones are not.
  CHECK(received_intensity({1.0, remission::reflector_at_least, 0.0, 1.0}) == 20.0);
  CHECK(rejected_argument([] { received_intensity({1.0, -0.1, 0.0, 1.0}); }) == "remission");
  CHECK(rejected_argument([] { received_intensity({1.0, 0.5, 1.6, 1.0}); }) == "incidence_rad");
  CHECK(rejected_argument([] { received_intensity({1.0, 0.5, 0.0, 0.0}); }) == "range_m");
  CHECK(received_intensity({1.0, 0.5, kPi / 2, 1.0}) == Approx(0.0).margin(1e-16));
}

TEST_CASE("intensity falls with the square of the range and the cosine of the incidence", "[EQ-2.18][property]") {
  rc::prop("I(2Z) = I(Z)/4, I linear in ρ, I(Θ) <= I(0)", [] {
    const double k = *uniform(0.1, 1000), rho = *uniform(0, 25), theta = *uniform(0, kPi / 2), z = *uniform(0.1, 30);
    const double i = received_intensity({k, rho, theta, z});
    RC_ASSERT(std::abs(received_intensity({k, rho, theta, 2 * z}) - i / 4) <= 1e-12 * i);
    RC_ASSERT(std::abs(received_intensity({k, 2 * rho, theta, z}) - 2 * i) <= 1e-12 * i);
    RC_ASSERT(i <= received_intensity({k, rho, 0.0, z}));
  });
}

TEST_CASE("spherical coordinates of the axes", "[EQ-2.19][analytic]") {
  CHECK(max_abs_difference(point_from_spherical(2, 0, 1.234), Vec3(0, 0, 2)) < 1e-15);
  CHECK(max_abs_difference(point_from_spherical(2, kPi / 2, 0), Vec3(2, 0, 0)) < 1e-15);
  CHECK(max_abs_difference(point_from_spherical(2, kPi / 2, kPi / 2), Vec3(0, 2, 0)) < 1e-15);
  CHECK(rejected_argument([] { point_from_spherical(1, -0.1, 0); }) == "polar_rad");
}

TEST_CASE("spherical coordinates keep the range and the polar angle", "[EQ-2.19][property]") {
  rc::prop("|p| = r and angle(p, z) = Θ", [] {
    const double r = *uniform(0.01, 100), polar = *uniform(0, kPi), azimuth = *uniform(-10, 10);
    const Vec3 p = point_from_spherical(r, polar, azimuth);
    RC_ASSERT(std::abs(p.norm() - r) < 1e-12 * r);
    RC_ASSERT(std::abs(std::atan2(std::hypot(p.x(), p.y()), p.z()) - polar) < 1e-12);
  });
}

TEST_CASE("the line scanner's beams lie in the l frame's x-z plane", "[ALG-line-scanner-point][ERR-2.11][analytic]") {
  CHECK(max_abs_difference(point_l_line_scanner(5, 0), Vec3(0, 0, 5)) < 1e-15);
  CHECK(max_abs_difference(point_l_line_scanner(5, kPi / 2), Vec3(5, 0, 0)) < 1e-15);
  CHECK(max_abs_difference(point_l_line_scanner(5, -3 * kPi / 4), Vec3(-5 / std::sqrt(2.0), 0, -5 / std::sqrt(2.0))) < 1e-14);
  // Eq. 2.19 with Θ = 90° would put the beams in the x-y plane, across the viewing axis z.
  CHECK(point_from_spherical(5, kPi / 2, 0.3).z() == Approx(0).margin(1e-15));
}

TEST_CASE("the line scanner is eq. 2.19 in the x-z half planes", "[ALG-line-scanner-point][property]") {
  rc::prop("p_l(r, φ) = spherical(r, |φ|, φ >= 0 ? 0 : π)", [] {
    const double r = *uniform(0, 30), phi = *uniform(-kPi, kPi);
    const Vec3 expected = point_from_spherical(r, std::abs(phi), phi >= 0 ? 0.0 : kPi);
    RC_ASSERT(max_abs_difference(point_l_line_scanner(r, phi), expected) < 1e-12 * (1 + r));
  });
}

TEST_CASE("spot area of a hand-picked diameter", "[EQ-2.21][analytic]") {
  CHECK(spot_area_m2(2.0) == Approx(kPi).epsilon(1e-15));
  CHECK(spot_area_m2(0.0) == 0.0);
  CHECK(rejected_argument([] { spot_area_m2(NAN); }) == "beam_diameter_m");
}

TEST_CASE("the spot area of the Gaussian beam uses its diameter, twice the radius of eq. 2.14", "[EQ-2.21][ERR-2.9][property]") {
  rc::prop("A(2w) = π w², A scales with the square of the diameter", [] {
    const double w0 = *uniform(1e-4, 5e-3), z = *uniform(0, 30), a = *uniform(0, 5);
    const double w = beam_radius_gaussian_m(w0, 905e-9, z);
    RC_ASSERT(std::abs(spot_area_m2(2 * w) - kPi * w * w) <= 1e-14 * kPi * w * w);
    RC_ASSERT(std::abs(spot_area_m2(a * 2 * w) - a * a * spot_area_m2(2 * w)) <= 1e-13 * (1 + a * a) * w * w);
  });
}

TEST_CASE("the far-field diameter at the largest ranges is finite while its value is", "[EQ-2.15][bad-input]") {
  // 2·tan(0.01)·1e308 ≈ 2.0001e306: representable, although 2·range is not (before: inf).
  const double d = beam_diameter_far_field_m(0.02, 1e308);
  CHECK(std::isfinite(d));
  CHECK(d == Approx(2.0 * std::tan(0.01) * 1e306 * 100.0).epsilon(1e-14));
}
