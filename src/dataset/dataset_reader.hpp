#pragma once
// Reads a dataset directory (docs/dataset.md) and checks it. Every problem is reported with file, line
// and field, and reading goes on past it; rows with problems are skipped and counted. Invalid laser
// readings (REP-117 nan / ±inf) are data, not problems: they are counted.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fovx/core/text_table.hpp"
#include "fovx/dataset/dataset.hpp"

namespace fovx::dataset {

struct ReadingCounts {
  long long valid = 0;
  long long invalid_nan = 0;        ///< nan: no valid measurement
  long long no_echo_inf = 0;        ///< +inf: no echo within max range
  long long too_close_neg_inf = 0;  ///< −inf: closer than the minimum range
};

struct DatasetReport {
  std::vector<std::string> problems;
  ReadingCounts readings;
  int skipped_rows = 0;
  int images_checked = 0;
  bool ok() const { return problems.empty(); }
};

/// Receivers that take the tables growing with the flight's length row by row, so that the Dataset
/// need not hold them (fovx map on a long flight). Each sees the rows the check accepts, in file order,
/// with the parts read before it (the manifest before all; the navigation, when kept, before any scan).
struct RowReceivers {
  /// Each accepted navigation solution; data.navigation then stays empty (a reader of scans that needs
  /// the solutions reads them alongside with NavigationRows).
  std::function<void(const Dataset& so_far, const NavigationRecord& record)> navigation;
  /// Each accepted scan, readings included; data.scans then holds the scans without their readings
  /// (index and times only, which the truth's check needs).
  std::function<void(const Dataset& so_far, LaserScan&& scan)> scan;
  /// Each accepted beam pose of truth/ (truth holds its extrinsics); truth->beams then stays empty.
  std::function<void(const Dataset& so_far, const Truth& truth, const BeamTruth& beam)> beam_truth;
};

struct ReadOptions {
  bool verify_images = false;  ///< open every PNG and check its type and size
  RowReceivers receivers;
};

/// navigation.csv row by row, checked as read_dataset checks it: next gives the next accepted solution;
/// each problem goes to report and its row is skipped and counted. The constructor throws a FileError
/// for a file that cannot be read or holds no header; a wrong header is a problem, and then no row is
/// given.
class NavigationRows {
public:
  NavigationRows(const std::filesystem::path& directory, const Geodetic& origin, DatasetReport& report);
  bool next(NavigationRecord& record);

private:
  TextTableReader table_;
  Geodetic origin_;
  DatasetReport& report_;
  bool header_ok_ = false;
  std::optional<double> last_t_valid_s_;  ///< of the last accepted solution
};

/// The manifest in text (the content of a manifest.json; source names it in errors). Throws FileError
/// naming source and line.
Manifest manifest_from_json_text(const std::string& text, const std::filesystem::path& source);

/// Everything that could be read; report says what could not and why. The parts are read in the order
/// manifest, navigation, scans, camera frames, truth.
Dataset read_dataset(const std::filesystem::path& directory, DatasetReport& report, const ReadOptions& options = {});

}  // namespace fovx::dataset
