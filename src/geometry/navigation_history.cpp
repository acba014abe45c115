#include "fovx/geometry/navigation_history.hpp"

#include <algorithm>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx {
namespace {

std::string solution_field(std::size_t i, const char* field) { return "navigation[" + std::to_string(i) + "]." + field; }

}  // namespace

NavigationHistory::NavigationHistory(std::vector<NavigationSolution> solutions, std::vector<double> t_publish_s)
    : solutions_(std::move(solutions)), t_publish_s_(std::move(t_publish_s)) {
  if (solutions_.empty()) throw InvalidArgument("navigation", "must hold at least one solution");
  if (!t_publish_s_.empty() && t_publish_s_.size() != solutions_.size()) {
    throw InvalidArgument("navigation", "needs one publication time per solution, or none");
  }
  for (std::size_t i = 0; i < solutions_.size(); ++i) {
    const double t = solutions_[i].t_nav_s;
    // Every solution is extrapolated from (EQ-2.13): a non-finite field would put non-finite poses, and
    // through them non-finite points, into the map.
    require_finite_navigation(solutions_[i], solution_field(i, ""));
    if (i > 0 && t <= solutions_[i - 1].t_nav_s) {
      throw InvalidArgument(solution_field(i, "t_nav_s"), "validity times must be strictly increasing");
    }
    if (t_publish_s_.empty()) continue;
    const double published = t_publish_s_[i];
    require_finite(published, solution_field(i, "t_publish_s"));
    if (published < t) throw InvalidArgument(solution_field(i, "t_publish_s"), "lies before the solution's validity time");
  }
}

const NavigationSolution* NavigationHistory::solution_for(double t_s, NavigationChoice choice) const {
  // NaN compares false with every time and would be served the last solution, −∞ none: neither is a time.
  require_finite(t_s, "t_s");
  const auto after =
      std::upper_bound(solutions_.begin(), solutions_.end(), t_s, [](double t, const NavigationSolution& nav) { return t < nav.t_nav_s; });
  auto k = static_cast<std::ptrdiff_t>(after - solutions_.begin()) - 1;
  if (choice == NavigationChoice::published_by && !t_publish_s_.empty()) {
    // The newest valid solution that has already been published (publication need not be in order).
    while (k >= 0 && t_publish_s_[static_cast<std::size_t>(k)] > t_s) --k;
  }
  return k < 0 ? nullptr : &solutions_[static_cast<std::size_t>(k)];
}

Transform<frame::o, frame::b> NavigationHistory::transform_o_from_b_at(double t_s, NavigationChoice choice,
                                                                       std::string_view argument) const {
  require_finite(t_s, argument);
  const NavigationSolution* nav = solution_for(t_s, choice);
  if (nav == nullptr) {
    // Named with the times it lies before: the bound is the navigation's, not t_s's.
    throw InvalidArgument(std::string(argument),
                          choice == NavigationChoice::valid_at
                              ? "lies before the first navigation solution (its t_nav_s is " + number_text(solutions_.front().t_nav_s) + ")"
                              : "lies before the first navigation solution is published (t_publish_s)");
  }
  return transform_o_from_b_checked(pose_extrapolated(*nav, t_s));
}

Transform<frame::o, frame::b> transform_o_from_b_checked(const PoseAtTime& pose) {
  return Transform<frame::o, frame::b>::from_rotation_translation(rotation_b_from_s(pose.euler), pose.t_o_b_m, "pose_b");
}

}  // namespace fovx
