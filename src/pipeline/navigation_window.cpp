#include "fovx/pipeline/navigation_window.hpp"

#include <cmath>

#include "fovx/core/file_error.hpp"

namespace fovx {

NavigationWindow::NavigationWindow(const std::filesystem::path& directory, const Geodetic& origin) {
  try {
    rows_.emplace(directory, origin, report_);
  } catch (const FileError&) {
    return;  // the dataset check names the file; without solutions every beam lies before the first
  }
  read_one();
  if (!records_.empty()) first_solution_s_ = records_.front().solution.t_nav_s;
}

void NavigationWindow::read_one() {
  dataset::NavigationRecord record;
  if (rows_ && rows_->next(record))
    records_.push_back(record);
  else
    rows_.reset();
}

std::optional<NavigationHistory> NavigationWindow::history_for(double t_first_s, double t_last_s) {
  while (rows_ && (records_.empty() || records_.back().solution.t_nav_s <= t_last_s)) read_one();
  while (records_.size() >= 2 && records_[1].solution.t_nav_s <= t_first_s) records_.pop_front();
  if (records_.empty()) return std::nullopt;
  std::vector<NavigationSolution> solutions;
  std::vector<double> t_publish_s;
  for (const auto& record : records_) {
    solutions.push_back(record.solution);
    t_publish_s.push_back(record.t_publish_s);
  }
  return NavigationHistory(std::move(solutions), std::move(t_publish_s));
}

}  // namespace fovx
