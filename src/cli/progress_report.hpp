#pragma once
// Progress of the long commands (simulate, map, fuse --all, validate, demo) on stderr: on a terminal one
// line rewritten in place; otherwise, in logs, a plain line at every tenth of each stage; nothing with
// --quiet. Results and summaries go to stdout either way.

#include <iosfwd>
#include <string>

namespace fovx::cli {

class ProgressReport {
public:
  /// Lines open with label ("fovx map").
  ProgressReport(std::ostream& err, std::string label, bool quiet);

  /// done of total items of stage ("scans mapped").
  void operator()(const std::string& stage, long long done, long long total);

private:
  std::ostream& err_;
  std::string label_;
  bool quiet_;
  bool terminal_;
  std::string stage_;
  long long tenths_shown_ = -1;
};

}  // namespace fovx::cli
