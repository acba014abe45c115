#include "fovx/cli/progress_report.hpp"

#include <unistd.h>
#include <cstdio>
#include <ostream>

namespace fovx::cli {

ProgressReport::ProgressReport(std::ostream& err, std::string label, bool quiet)
    : err_(err), label_(std::move(label)), quiet_(quiet), terminal_(isatty(fileno(stderr)) != 0) {}

void ProgressReport::operator()(const std::string& stage, long long done, long long total) {
  if (quiet_ || total <= 0) return;
  if (stage != stage_) {
    stage_ = stage;
    tenths_shown_ = -1;
  }
  if (terminal_) {
    err_ << "\r" << label_ << ": " << stage << " " << done << " / " << total << "        " << std::flush;
    if (done == total) err_ << "\n";
    return;
  }
  const long long tenths = done * 10 / total;
  if (tenths <= tenths_shown_ || (tenths == 0 && done < total)) return;
  tenths_shown_ = tenths;
  err_ << label_ << ": " << stage << " " << done << " / " << total << "\n";
}

}  // namespace fovx::cli
