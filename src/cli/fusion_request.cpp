#include "fovx/cli/fusion_request.hpp"

#include <cmath>
#include <filesystem>
#include <ostream>

#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/map/mapping_work.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;

SignificanceCombination combination_of(const std::string& name) {
  if (name == "product") return SignificanceCombination::product;
  if (name == "minimum") return SignificanceCombination::minimum;
  throw InvalidArgument("combination", "must be product or minimum, not '" + name + "'");
}

FreeMarkingRule point_rule_of(const std::string& name, const ApproachParameters& approach) {
  if (name == "plain") return FreeMarkingRule::plain();
  if (name != "C" && name != "keep") throw InvalidArgument("point_rule", "must be plain, C or keep, not '" + name + "'");
  if (approach.approach != FreeMarkingApproach::C)
    throw InvalidArgument("point_rule", name + " needs the map's approach C (its tolerances)");
  return name == "C" ? FreeMarkingRule::approach_c(approach.c_tolerances)
                     : FreeMarkingRule::approach_c_keeping_occupied(approach.c_tolerances);
}

SnapshotWeight snapshot_weight_of(const std::string& name) {
  if (name == "point") return SnapshotWeight::per_point;
  if (name == "cell") return SnapshotWeight::per_cell;
  throw InvalidArgument("snapshot_weight", "must be point or cell, not '" + name + "'");
}

// The points' parameters of the request; a step of 0 becomes the cell at the laser's reach (ERR-4.20).
FusionModelParameters model_parameters(const FusionRequest& r, const MapRequest& map, double laser_reach_m) {
  require_finite(r.step_rad, "fusion_step");
  if (r.step_rad < 0.0) throw InvalidArgument("fusion_step", "must be ≥ 0 (0: the map's cell at the laser's Z_max)");
  require_positive(r.z_min_m, "z_min");
  require_positive_or_infinite(r.z_max_f_m, "z_max_f");
  if (r.buffered_scans < 1) throw InvalidArgument("fusion_scans", "must be at least 1");
  FusionModelParameters p;
  p.step_rad = r.step_rad > 0.0 ? r.step_rad : map_sampling_step_rad(map.resolution_m, laser_reach_m);
  p.z_min_m = r.z_min_m;
  p.combination = combination_of(r.combination);
  p.point_rule = point_rule_of(r.point_rule, map.approach);
  p.weight = snapshot_weight_of(r.snapshot_weight);
  return p;
}

}  // namespace

std::unique_ptr<FusionRunInputs> fusion_run_inputs(const MapRequest& request, const std::string& command, std::ostream& err) {
  const FusionRequest& fusion = *request.fusion;
  auto s = std::make_unique<FusionRunInputs>();
  s->data = consumed_dataset(request.dataset_dir, command, request.damaged_rows, err);
  if (s->data.scans.empty()) throw FileError(request.dataset_dir, 0, "", "has no scan that could be read: nothing to map");
  const dataset::LaserDescription& laser = s->data.manifest.laser;
  require_mapping_work_bounded(MappingWork{static_cast<long long>(s->data.scans.size()), laser.beam_count, laser.max_range_m,
                                           request.resolution_m, request.approach.a_extra_levels});
  s->resolution_m = request.resolution_m;
  s->approach = request.approach;
  s->navigation = navigation_history(s->data);
  if (!s->navigation) throw FileError(request.dataset_dir, 0, "", "has no navigation solution: nothing can be placed in o");
  s->laser = inverse_model_presets::laser_hit_p08();
  s->snapshot = snapshot_parameters_for(s->laser);
  s->snapshot.polygon.max_range_m = fusion.z_max_f_m;
  s->model = model_parameters(fusion, request, s->data.manifest.laser.max_range_m);
  s->buffered_scans = fusion.buffered_scans;
  s->scans = dataset_scan_rays(s->data, s->rays);
  for (std::size_t k = 0; k < s->scans.size(); ++k) {
    require_scan_inside_tree(s->scans[k], s->data.scans[k], s->data.directory, request.resolution_m);
  }
  return s;
}

nlohmann::ordered_json fusion_json(const FusionRequest& r, const FusionModelParameters& p, const FusedMapStatistics& s) {
  nlohmann::ordered_json j{
      {"step_rad", p.step_rad},
      {"z_min_m", p.z_min_m},
      // JSON has no infinity: the conformance protocol's spelling (spec/conformance.md).
      {"z_max_f_m", std::isfinite(r.z_max_f_m) ? nlohmann::ordered_json(r.z_max_f_m) : nlohmann::ordered_json("Infinity")},
      {"combination", r.combination},
      {"buffered_scans", r.buffered_scans},
      {"point_rule", r.point_rule},
      {"exposures", s.exposures},
      {"point_rays", s.point_rays},
      {"sampling",
       {{"directions", s.directions},
        {"no_polygon", s.no_polygon},
        {"grazing", s.grazing},
        {"far", s.far},
        {"no_laser_distance", s.no_laser_distance},
        {"outside_tree", s.outside_tree}}}};
  // Only the variant names itself, so that the printed method's summary stays as it was.
  if (p.weight != SnapshotWeight::per_point) j["snapshot_weight"] = r.snapshot_weight;
  return j;
}

}  // namespace fovx::cli
