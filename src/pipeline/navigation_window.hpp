#pragma once
// spec: ALG-sensor-pose-at-time (spec/2.2-frames.md) — the navigation solutions that a stream of scans
// needs, read from a dataset's navigation.csv as the scans advance in time: a stream's memory then does
// not grow with the flight's navigation either.

#include <deque>
#include <filesystem>
#include <optional>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/geometry/navigation_history.hpp"

namespace fovx {

class NavigationWindow {
public:
  /// Reads directory's navigation.csv with the dataset check's rules (a file it cannot read gives no
  /// solution); its problems are the check's and are not reported again.
  NavigationWindow(const std::filesystem::path& directory, const Geodetic& origin);
  NavigationWindow(const NavigationWindow&) = delete;
  NavigationWindow& operator=(const NavigationWindow&) = delete;

  /// t_nav_s of the recording's first solution; +inf without any.
  double first_solution_s() const { return first_solution_s_; }

  /// The solutions that serve every time in [t_first_s, t_last_s] as the whole recording's history
  /// would (NavigationChoice::valid_at): from the latest one valid at or before t_first_s (else the
  /// first) to the first one valid after t_last_s, as far as the file goes; nullopt without any.
  /// t_first_s must not decrease from call to call: what serves only earlier times is dropped.
  std::optional<NavigationHistory> history_for(double t_first_s, double t_last_s);

private:
  dataset::DatasetReport report_;  ///< the rows' problems, already reported by the dataset check
  std::optional<dataset::NavigationRows> rows_;
  std::deque<dataset::NavigationRecord> records_;
  double first_solution_s_ = INFINITY;

  void read_one();
};

}  // namespace fovx
