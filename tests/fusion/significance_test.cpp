// spec: EQ-4.10, EQ-4.11, EQ-4.12, EQ-4.13, EQ-4.14, ALG-fused-significance
// The significance of approximated points (§4.5.1): their model, and how distance from the laser data and
// range from the camera reduce η_l.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/fusion/significance.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;

namespace {

const double kSqrtTwoPi = std::sqrt(2.0 * std::numbers::pi);

}  // namespace

TEST_CASE("an approximated point's model: σ_E and η in the laser's, its peak by hand", "[EQ-4.10][analytic]") {
  const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();  // σ_l 0.03 m, peak 0.8
  const InverseSensorModel m = approximated_point_model(laser, 0.06, laser.eta / 2, 30.0);
  CHECK(m.sigma_m == 0.06);
  CHECK(m.p_free == laser.p_free);
  // Peak p_unknown + η/(σ_E√(2π)): half the significance over twice the spread is a quarter of the rise.
  CHECK(peak_probability(m) == Approx(0.5 + 0.3 / 4).epsilon(1e-12));
  CHECK(object_probability(m, 10.0, 10.0) == Approx(0.3 / 4).epsilon(1e-12));
  CHECK(object_probability(m, 10.06, 10.0) == Approx((laser.eta / 2 / (0.06 * kSqrtTwoPi)) * std::exp(-0.5)).epsilon(1e-12));
  CHECK_THROWS_WITH(approximated_point_model(laser, 0.01, laser.eta, 30.0), Catch::Contains("sigma_e_m"));
  CHECK_THROWS_WITH(approximated_point_model(laser, 0.06, -0.1, 30.0), Catch::Contains("eta"));
  CHECK_THROWS_WITH(approximated_point_model(laser, NAN, laser.eta, 30.0), Catch::Contains("sigma_e_m"));
}

TEST_CASE("the point's η and Z_max,F are rejected by their own names, apart from the laser's eta and z_max_m", "[EQ-4.10][analytic]") {
  const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
  const auto rejected = [&](double eta_point, double z_max_f_m, InverseSensorModel l) {
    return test::rejected_argument([&] { approximated_point_model(l, 0.06, eta_point, z_max_f_m); });
  };
  CHECK(rejected(NAN, 30.0, laser) == "eta_point");
  CHECK(rejected(-0.01, 30.0, laser) == "eta_point");
  // η_max(σ_E = 0.06 m) = (1 − 0.5)·0.06·√(2π) = 0.0752 (EQ-2.26): just above it is not admissible.
  CHECK(rejected(0.5 * 0.06 * kSqrtTwoPi * (1 + 1e-9), 30.0, laser) == "eta_point");
  CHECK(rejected(0.5 * 0.06 * kSqrtTwoPi, 30.0, laser) == "(nothing rejected)");
  CHECK(rejected(laser.eta, NAN, laser) == "z_max_f_m");
  CHECK(rejected(laser.eta, 0.0, laser) == "z_max_f_m");
  InverseSensorModel broken = laser;
  broken.eta = NAN;
  CHECK(rejected(laser.eta, 30.0, broken) == "eta");
}

TEST_CASE("an approximated point never gets more significance than a raw hit at the same range",
          "[EQ-4.10][ALG-fused-significance][property]") {
  rc::prop("random σ_E ≥ σ_l and reductions", [] {
    const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
    const double sigma_e = laser.sigma_m * *test::uniform(1.0, 20.0);
    const double eta = fused_significance(laser.eta, laser.eta * *test::uniform(0, 1), laser.eta * *test::uniform(0, 1),
                                          *rc::gen::element(SignificanceCombination::product, SignificanceCombination::minimum));
    const InverseSensorModel m = approximated_point_model(laser, sigma_e, eta, laser.z_max_m);
    const double z_p = *test::uniform(0.5, 29.0), z = *test::uniform(0.0, 30.0);
    RC_ASSERT(peak_probability(m) <= peak_probability(laser) + 1e-15);
    RC_ASSERT(object_probability(m, z_p, z_p) <= object_probability(laser, z_p, z_p) + 1e-15);
    const double p = *inverse_sensor_probability(m, z, z_p);
    RC_ASSERT(p > 0.0);
    RC_ASSERT(p < 1.0);
    // A wider σ_E with the same η lowers the peak.
    const InverseSensorModel wider = approximated_point_model(laser, 2 * sigma_e, eta, laser.z_max_m);
    RC_ASSERT(peak_probability(wider) <= peak_probability(m));
  });
}

TEST_CASE("η_d inside, at and outside the laser trapezoid, by hand", "[EQ-4.11][ERR-4.10][analytic]") {
  CHECK(eta_by_distance(0.06, 2.0, 1.5) == 0.06);  // inside: |kp̃| ≤ |kl|
  CHECK(eta_by_distance(0.06, 2.0, 2.0) == 0.06);  // on the far leg
  CHECK(eta_by_distance(0.06, 2.0, 4.0) == fovx::test::near_exact(0.03));
  CHECK(eta_by_distance(0.06, 0.0, 0.0) == 0.06);
  CHECK(eta_by_distance(0.06, 0.0, 1.0) == 0.0);  // a trapezoid of no width supports nothing beside it
  CHECK_THROWS_WITH(eta_by_distance(0.06, -1.0, 1.0), Catch::Contains("kl_m"));
  CHECK_THROWS_WITH(eta_by_distance(0.06, 1.0, INFINITY), Catch::Contains("kp_m"));
}

TEST_CASE("η_d is continuous at the leg, never above η_l, and falls with the distance outside", "[EQ-4.11][property]") {
  rc::prop("random trapezoid widths and distances", [] {
    const double eta_l = *test::uniform(0, 0.07), kl = *test::uniform(0, 10), kp = *test::uniform(0, 50);
    const double further = kp + *test::uniform(0, 20);
    RC_ASSERT(eta_by_distance(eta_l, kl, kp) <= eta_l);
    RC_ASSERT(eta_by_distance(eta_l, kl, further) <= eta_by_distance(eta_l, kl, kp));
    RC_ASSERT(std::abs(eta_by_distance(eta_l, kl, kl * (1 + 1e-12)) - eta_l) < 1e-12);
  });
}

TEST_CASE("the intercept theorem and the camera's pixels per metre, by hand", "[EQ-4.12][EQ-4.13][analytic]") {
  CHECK(intercept_size_m(0.5, 0.008, 20.0) == fovx::test::near_exact(0.0002));  // 0.5 m at 20 m on an 8 mm image distance
  CHECK(pixels_per_metre(290.0, 10.0) == fovx::test::near_exact(29.0));         // the edge image's camera at 10 m
  CHECK(pixels_per_metre(580.0, 29.0) == fovx::test::near_exact(20.0));
  CHECK_THROWS_WITH(pixels_per_metre(580.0, 0.0), Catch::Contains("z_m"));
  CHECK(test::rejected_argument([] { pixels_per_metre(NAN, 10.0); }) == "f_px");
  CHECK_THROWS_WITH(intercept_size_m(1.0, 0.01, -2.0), Catch::Contains("z_b_m"));
}

TEST_CASE("an object's image shrinks as it recedes: a·Z_b is constant, and n(Z)·Z is f", "[EQ-4.12][EQ-4.13][property]") {
  rc::prop("random sizes and ranges", [] {
    const double b = *test::uniform(0.01, 10), z_a = *test::uniform(0.001, 0.1), z1 = *test::uniform(0.5, 100),
                 z2 = *test::uniform(0.5, 100);
    RC_ASSERT(std::abs(intercept_size_m(b, z_a, z1) * z1 - intercept_size_m(b, z_a, z2) * z2) < 1e-12 * b);
    const double f = *test::uniform(10, 2000);
    RC_ASSERT(std::abs(pixels_per_metre(f, z1) * z1 - f) < 1e-9 * f);
  });
}

TEST_CASE("η(Z) is η_l up to Z_min and η_l·Z_min/Z beyond, by hand", "[EQ-4.14][ERR-4.11][analytic]") {
  CHECK(eta_by_range(0.06, 5.0, 10.0) == 0.06);
  CHECK(eta_by_range(0.06, 10.0, 10.0) == 0.06);
  CHECK(eta_by_range(0.06, 20.0, 10.0) == fovx::test::near_exact(0.03));
  CHECK(eta_by_range(0.06, 40.0, 10.0) == fovx::test::near_exact(0.015));
  CHECK_THROWS_WITH(eta_by_range(0.06, 20.0, 0.0), Catch::Contains("z_min_m"));
  CHECK_THROWS_WITH(eta_by_range(0.06, -1.0, 10.0), Catch::Contains("z_m"));
}

TEST_CASE("η(Z) never rises with the range and is continuous at Z_min", "[EQ-4.14][property]") {
  rc::prop("random ranges", [] {
    const double eta_l = *test::uniform(0, 0.07), z_min = *test::uniform(0.1, 50), z = *test::uniform(0.01, 200);
    const double farther = z + *test::uniform(0, 100);
    RC_ASSERT(eta_by_range(eta_l, farther, z_min) <= eta_by_range(eta_l, z, z_min));
    RC_ASSERT(eta_by_range(eta_l, z, z_min) <= eta_l);
    RC_ASSERT(std::abs(eta_by_range(eta_l, z_min * (1 + 1e-12), z_min) - eta_l) < 1e-12);
  });
}

TEST_CASE("the reductions combined as a product and as a minimum, by hand", "[ALG-fused-significance][ERR-4.16][analytic]") {
  CHECK(fused_significance(0.06, 0.03, 0.015, SignificanceCombination::product) == fovx::test::near_exact(0.0075));
  CHECK(fused_significance(0.06, 0.03, 0.015, SignificanceCombination::minimum) == 0.015);
  CHECK(fused_significance(0.06, 0.06, 0.06, SignificanceCombination::product) == 0.06);
  CHECK(fused_significance(0.0, 0.0, 0.0, SignificanceCombination::product) == 0.0);
  CHECK_THROWS_WITH(fused_significance(0.06, 0.07, 0.01, SignificanceCombination::product), Catch::Contains("eta_d"));
  CHECK_THROWS_WITH(fused_significance(0.06, 0.01, NAN, SignificanceCombination::minimum), Catch::Contains("eta_z"));
}

TEST_CASE("the combined η is at most each reduction, and the product at most the minimum", "[ALG-fused-significance][property]") {
  rc::prop("random reductions", [] {
    const double eta_l = *test::uniform(0, 0.07);
    const double eta_d = eta_l * *test::uniform(0, 1), eta_z = eta_l * *test::uniform(0, 1);
    const double product = fused_significance(eta_l, eta_d, eta_z, SignificanceCombination::product);
    const double minimum = fused_significance(eta_l, eta_d, eta_z, SignificanceCombination::minimum);
    RC_ASSERT(product <= minimum);
    RC_ASSERT(minimum <= eta_d);
    RC_ASSERT(minimum <= eta_z);
    RC_ASSERT(product >= 0.0);
  });
}
