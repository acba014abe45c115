#include "fovx/pipeline/dataset_mapping.hpp"

#include <chrono>
#include <cmath>

#include "fovx/core/text_table.hpp"
#include "fovx/map/mapping_work.hpp"
#include "fovx/pipeline/navigation_window.hpp"

namespace fovx {
namespace {

using Clock = std::chrono::steady_clock;

// What the receivers of read_dataset build up while the rows arrive.
class MappingWhileReading {
public:
  MappingWhileReading(const DatasetMappingParameters& setup, long long scan_rows, const std::function<void(long long)>& scan_mapped)
      : mapper_(setup.resolution_m, setup.approach, setup.model, setup.clamping),
        resolution_m_(setup.resolution_m),
        extra_levels_(setup.approach.a_extra_levels),
        scan_rows_(scan_rows),
        surface_(setup.resolution_m),
        scan_mapped_(scan_mapped) {}

  void map_scan(const dataset::Dataset& so_far, dataset::LaserScan&& scan) {
    if (!rays_) {
      // Refused before the first ray, when the manifest has told the beams and their reach.
      const dataset::LaserDescription& laser = so_far.manifest.laser;
      require_mapping_work_bounded(MappingWork{scan_rows_, laser.beam_count, laser.max_range_m, resolution_m_, extra_levels_});
      rays_.emplace(so_far);
      navigation_.emplace(so_far.directory, so_far.manifest.origin);
    }
    const auto [t_first_s, t_last_s] = ScanRayMaker::beam_time_span_s(scan);
    const std::optional<NavigationHistory> navigation = navigation_->history_for(t_first_s, t_last_s);
    const ScanRays rays = rays_->rays_with(scan, navigation ? &*navigation : nullptr, navigation_->first_solution_s(), counts_);
    require_scan_inside_tree(rays, scan, so_far.directory, resolution_m_);
    const auto started = Clock::now();
    mapper_.add_scan(rays);
    mapping_time_ += Clock::now() - started;
    finite_readings_.emplace_back(scan.ranges_m.size());
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) finite_readings_.back()[i] = std::isfinite(scan.ranges_m[i]);
    if (scan_mapped_) scan_mapped_(mapper_.statistics().scans);
  }

  // As true_hit_points_o: the beams whose reading is finite, the truth's scan column read as the
  // scan's position among the scans read.
  void add_true_hit(const dataset::Dataset& so_far, const dataset::Truth& truth, const dataset::BeamTruth& b) {
    const auto scan = static_cast<std::size_t>(b.scan), beam = static_cast<std::size_t>(b.beam);
    if (scan >= finite_readings_.size() || beam >= finite_readings_[scan].size()) return;
    if (!finite_readings_[scan][beam]) return;
    if (const auto p = true_hit_point_o(so_far.manifest.laser, truth, b)) surface_.add(*p);
  }

  MappedDataset finished(const dataset::Dataset& data) {
    MappedDataset result;
    result.statistics = mapper_.statistics();
    result.rays = counts_;
    result.tree_memory_bytes = mapper_.tree().memoryUsage();
    if (data.scans.empty()) return result;
    const auto started = Clock::now();
    result.map = mapper_.map_at_resolution();
    mapping_time_ += Clock::now() - started;
    result.mapping_time_s = std::chrono::duration<double>(mapping_time_).count();
    result.data_duration_s = data.scans.back().t_start_s - data.scans.front().t_start_s + data.manifest.laser.scan_period_s;
    if (data.truth) result.holes = surface_.holes_in(*result.map);
    return result;
  }

private:
  FreeMarkingMapper mapper_;
  double resolution_m_;
  int extra_levels_;
  long long scan_rows_;                         ///< the rows of scans.csv: the most scans the run can map
  std::optional<ScanRayMaker> rays_;            ///< made at the first scan, when the manifest has been read
  std::optional<NavigationWindow> navigation_;  ///< navigation.csv read alongside the scans
  RayCounts counts_;
  Clock::duration mapping_time_{};
  std::vector<std::vector<bool>> finite_readings_;
  TrueSurfaceCells surface_;
  const std::function<void(long long)>& scan_mapped_;
};

}  // namespace

MappedDataset map_dataset_while_reading(const std::filesystem::path& directory, const DatasetMappingParameters& setup,
                                        dataset::DatasetReport& report, const std::function<void(long long)>& scan_mapped) {
  MappingWhileReading mapping(setup, data_rows_in(directory / dataset::files::scans), scan_mapped);
  dataset::ReadOptions options;
  // The check's read need not keep the solutions: the scans read them again alongside (NavigationWindow).
  options.receivers.navigation = [](const dataset::Dataset&, const dataset::NavigationRecord&) {};
  options.receivers.scan = [&](const dataset::Dataset& so_far, dataset::LaserScan&& scan) { mapping.map_scan(so_far, std::move(scan)); };
  options.receivers.beam_truth = [&](const dataset::Dataset& so_far, const dataset::Truth& truth, const dataset::BeamTruth& beam) {
    mapping.add_true_hit(so_far, truth, beam);
  };
  const dataset::Dataset data = dataset::read_dataset(directory, report, options);
  return mapping.finished(data);
}

}  // namespace fovx
