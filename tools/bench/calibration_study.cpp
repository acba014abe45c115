// The Monte Carlo study of §3.1.5 (Fig. 3.10): the calibration error over the number of views for three
// simulated configurations, 500 runs per point. Not a test: it measures and prints; a short version
// runs as the ctest calibration_study_smoke.
//
//   sim. VGA          after Zhang & Pless: 640×480, f = 580 px, corners at pixel level, E/F single laser points
//   sim. XGA          after Li et al.: 1024×768, f = 928 px (the same field of view), otherwise as VGA
//   sim. VGA mean+sub the dissertation's: 640×480, regression line over the laser points (E, F by EQ-3.3),
//                     corners to 1/10 px
//   sim. VGA beam-on-line+subpixel  as the last, but E, F where the peak beams meet the line (ERR-3.5)
//
// Image noise σ = 0.5 px (Gaussian) before the rounding; laser range noise σ = 0.05 m, uniformly distributed
// as the thesis says (--gaussian for normal noise). Beams every 0.25°. Views: random target poses that both
// sensors see fully. The solver starts at zero rotation and translation, as in the thesis. Per run the
// absolute errors of the translation's and of the three Euler angles' components; averaged over the runs;
// ε_t and ε_Φ the means of the three components.
//
// Usage: fovx_bench_calibration [--runs N] [--min-views N] [--max-views N] [--gaussian] --out DIR
// Plot with: /usr/bin/python3 tools/plots/calibration_study.py DIR --img-dir docs/img

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench_cli.hpp"
#include "fovx/calibration/calibration_errors.hpp"
#include "fovx/calibration/synthetic_views.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"
#include "fovx/sensors/camera.hpp"
#include "fovx/sensors/scan_geometry.hpp"
#include "fovx/sim/parallel_for.hpp"

namespace {

using namespace fovx;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Configuration {
  const char* name;
  Camera camera;
  double corner_quantum_px;  ///< corners are rounded to multiples of this
  enum class LaserFeature { single_point, projection_onto_line, beam_on_line };
  LaserFeature laser;  ///< E/F: the outermost points, their feet on the regression line (EQ-3.3), or
                       ///< where their beams meet the line (ERR-3.5)
};

struct StudyOptions {
  int runs = 500, min_views = 6, max_views = 30;
  bool gaussian_range_noise = false;
  std::filesystem::path out;
};

struct Errors {
  double t_m = 0.0, phi_deg = 0.0;
  bool diverged = false;
};

// A distortion-free camera with square pixels and the principal point at the image centre.
Camera pinhole(int width_px, int height_px, double focal_px) {
  return Camera{width_px, height_px, focal_px, focal_px, 0.0, 0.5 * (width_px - 1), 0.5 * (height_px - 1), {}};
}

Mat4 true_mounting() {
  return homogeneous_transform(rotation_b_from_s(EulerAngles{1.5 * kDeg, -2.0 * kDeg, 1.0 * kDeg}), Vec3(0.012, 0.083, -0.015));
}

double quantised(double v, double quantum) { return quantum * std::round(v / quantum); }

double range_noise(Rng& rng, bool gaussian) {
  constexpr double sigma = 0.05;
  return gaussian ? sigma * rng.standard_normal() : sigma * std::sqrt(3.0) * (2.0 * rng.uniform01() - 1.0);
}

// The laser's noisy points on the black triangle, left to right (beams every 0.25° in l's x-z plane);
// with strips, the first and last are the beams nearest the legs' crossings (the reflector peaks, ±½
// step), otherwise the outermost beams inside the triangle (a range edge, up to a step inside).
std::vector<Vec3> laser_points_on_target(const Mat4& T_l_from_t, const TargetTriangle& tri, Rng& rng, bool gaussian, bool strips) {
  const Mat4 T_t_from_l = inverse_transform(T_l_from_t);
  const Vec3 normal_l = T_l_from_t.topLeftCorner<3, 3>().col(2), origin_l = T_l_from_t.topRightCorner<3, 1>();
  std::vector<Vec3> points;
  for (int i = -540; i <= 540; ++i) {
    const Vec3 d = point_l_line_scanner(1.0, i * 0.25 * kDeg);
    const double denom = normal_l.dot(d);
    if (std::abs(denom) < 1e-9) continue;
    const double r = normal_l.dot(origin_l) / denom;
    if (r <= 0.0) continue;
    const Vec3 p_t = transform_point(T_t_from_l, r * d);
    const double half_width = 0.5 * tri.base_m * (1.0 - p_t.y() / tri.height_m);
    // With strips, one beam beyond each leg still counts when it lies nearer the leg than the last inside.
    const double margin = strips ? 0.5 * 0.25 * kDeg * r / std::max(0.2, std::abs(normal_l.normalized().dot(d))) : 0.0;
    if (p_t.y() < 0.0 || p_t.y() > tri.height_m || std::abs(p_t.x()) > half_width + margin) continue;
    points.push_back((r + range_noise(rng, gaussian)) * d);
  }
  return points;
}

// One noisy view, or nullopt when the target is not fully seen (corners outside the image, < 3 points).
std::optional<CalibrationView> noisy_view(const Configuration& c, const Mat4& T_c_from_l, Rng& rng, bool gaussian) {
  const TargetTriangle tri;
  const Mat4 T_c_from_t = random_target_pose(T_c_from_l, rng, tri);
  auto view = exact_target_view(c.camera.camera_matrix(), T_c_from_l, T_c_from_t, tri);
  if (!view) return std::nullopt;
  for (Vec2* q : {&view->a_px, &view->b_px, &view->c_px}) {
    if (q->x() < 5 || q->y() < 5 || q->x() > c.camera.width_px - 6 || q->y() > c.camera.height_px - 6) return std::nullopt;
    *q = Vec2(quantised(q->x() + 0.5 * rng.standard_normal(), c.corner_quantum_px),
              quantised(q->y() + 0.5 * rng.standard_normal(), c.corner_quantum_px));
  }
  const bool strips = c.laser != Configuration::LaserFeature::single_point;
  const auto points = laser_points_on_target(inverse_transform(T_c_from_l) * T_c_from_t, tri, rng, gaussian, strips);
  if (points.size() < 3) return std::nullopt;
  using F = Configuration::LaserFeature;
  const Line3 line = regression_line(points);
  switch (c.laser) {
    case F::single_point:
      view->E_l_m = points.front();
      view->F_l_m = points.back();
      break;
    case F::projection_onto_line:
      view->E_l_m = projection_onto_line(line.m0, line.n, points.front());
      view->F_l_m = projection_onto_line(line.m0, line.n, points.back());
      break;
    case F::beam_on_line:
      view->E_l_m = beam_meeting_line(line, points.front());
      view->F_l_m = beam_meeting_line(line, points.back());
      break;
  }
  return view;
}

Errors run_once(const Configuration& c, int views_wanted, std::uint64_t seed, bool gaussian) {
  Rng rng(seed);
  const Mat4 truth = true_mounting();
  std::vector<CalibrationView> views;
  while (static_cast<int>(views.size()) < views_wanted) {
    if (auto v = noisy_view(c, truth, rng, gaussian)) views.push_back(*v);
  }
  const CalibrationResult r = solve_extrinsics(views, c.camera.camera_matrix(), Mat4::Identity());
  const CalibrationErrors e = calibration_errors(r.T_c_from_l, truth);
  // A run counts as diverged when it ends far from the truth (a wrong basin), whatever its residual.
  const bool diverged = e.translation_m > 0.1 || e.rotation_deg > 5.0;
  return Errors{e.translation_m, e.rotation_deg, diverged};
}

}  // namespace

int main(int argc, char** argv) {
  StudyOptions o;
  std::string out_arg;
  CLI::App app{"The Monte Carlo study of Fig. 3.10: calibration error against the number of views"};
  app.add_option("--runs", o.runs, "Runs per configuration and number of views")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--min-views", o.min_views, "Fewest views")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-views", o.max_views, "Most views")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("--gaussian", o.gaussian_range_noise, "Normal laser range noise instead of the uniform noise of the thesis");
  app.add_option("--out", out_arg, "Directory for calibration_study.csv")->required();
  if (const auto status = fovx::bench::parse_failure(app, argc, argv)) return *status;
  if (o.max_views < o.min_views) {
    std::fprintf(stderr, "fovx_bench_calibration: --max-views must be at least --min-views\n");
    return 2;
  }
  o.out = out_arg;
  using F = Configuration::LaserFeature;
  const std::vector<Configuration> configurations{{"sim. VGA", pinhole(640, 480, 580.0), 1.0, F::single_point},
                                                  {"sim. XGA", pinhole(1024, 768, 928.0), 1.0, F::single_point},
                                                  {"sim. VGA mean+subpixel", pinhole(640, 480, 580.0), 0.1, F::projection_onto_line},
                                                  {"sim. VGA beam-on-line+subpixel", pinhole(640, 480, 580.0), 0.1, F::beam_on_line}};
  std::filesystem::create_directories(o.out);
  std::ofstream csv(o.out / "calibration_study.csv");
  csv << "configuration,views,eps_t_m,eps_phi_deg,diverged_runs\n";
  const auto started = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < configurations.size(); ++k) {
    const Configuration& c = configurations[k];
    for (int n = o.min_views; n <= o.max_views; ++n) {
      std::vector<Errors> errors(static_cast<std::size_t>(o.runs));
      sim::parallel_for(o.runs, 0, [&](int run) {
        errors[static_cast<std::size_t>(run)] =
            run_once(c, n, derived_seed(20161215, k, static_cast<std::uint64_t>(n * 100000 + run)), o.gaussian_range_noise);
      });
      double t = 0, phi = 0;
      int suspect = 0;
      for (const Errors& e : errors) {
        t += e.t_m / o.runs;
        phi += e.phi_deg / o.runs;
        suspect += e.diverged;
      }
      csv << c.name << "," << n << "," << t << "," << phi << "," << suspect << "\n";
      std::printf("%-24s n = %2d: eps_t %.4f m, eps_phi %.3f deg (%d of %d runs diverged)\n", c.name, n, t, phi, suspect, o.runs);
      std::fflush(stdout);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("%zu configurations × %d sample sizes × %d runs in %.1f s; wrote %s\n", configurations.size(), o.max_views - o.min_views + 1,
              o.runs, seconds, (o.out / "calibration_study.csv").c_str());
  return 0;
}
