#pragma once
// Progress of a long run of the pipeline: done of total items of stage ("scans mapped and fused"). The
// command line shows it (cli/progress_report.hpp); a caller that does not want it passes nothing.

#include <functional>
#include <string>

namespace fovx {

using StageProgress = std::function<void(const std::string& stage, long long done, long long total)>;

}  // namespace fovx
