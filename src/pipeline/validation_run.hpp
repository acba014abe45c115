#pragma once
// spec: ALG-validation-trees, ALG-detection-curves (spec/4.6-validation.md) — §4.6.2 over a simulated
// dataset: the trees OT_T, OT_L,1:i, OT_F,1:i, OT_S and OT_G, Table 4.3 after every scan, the ceiling of
// the extension, what each map found of each object of the scene, and the checks of §4.6.2. The maps
// take the setup's one cell and approach, those the fusion samples with. `fovx validate` writes it
// (cli/validate_command.hpp, docs/validation.md).

#include <octomap/OcTree.h>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fovx/pipeline/fusion_run_inputs.hpp"
#include "fovx/pipeline/stage_progress.hpp"
#include "fovx/sim/scene.hpp"
#include "fovx/validation/detection_curves.hpp"
#include "fovx/validation/extension_ceiling.hpp"
#include "fovx/validation/ground_plane.hpp"

namespace fovx {

struct ValidationParameters {
  int camera_step_px = 2;  ///< OT_G: every this many pixels of each true range image
  int tree_height = 12;    ///< h of n = 8^h (ERR-4.14)
};

/// Eq. 4.16 (NaN without a signal cell) and signal detection's d' of one table.
struct TableMeasures {
  double eq_4_16 = 0.0;
  double d_prime = 0.0;
};
TableMeasures table_measures(const ContingencyTable& t);

/// OT_T's hits on the ground, E_G through them, and OT_S: OT_T and the plane's cells over the columns
/// both maps know (ERR-4.17).
struct GroundSignal {
  GroundPlaneFit fit;
  OccupiedCells plane_cells;
  OccupiedCells ot_s;
};

/// The cells of the true surfaces each sensor saw, out to its maximum range; OT_G is their union.
struct TrueSurfaceCells {
  OccupiedCells laser, camera;
  OccupiedCells ot_g() const { return union_of(laser, camera); }
};

/// The ceiling of the extension, and how much of it the fused map reached.
struct CeilingOutcome {
  ExtensionCeiling ceiling;
  double share_of_ceiling = 0.0;  ///< NaN where the camera saw no plane cell beyond OT_T
  double achieved_ratio = 0.0;    ///< d'_S,F as printed over d'_T,F at the end
};

/// A cell OT_T holds occupied and the final OT_F does not: what the fused map holds there, and whether
/// it lies on E_G or on a true surface (the explanation the check n_Hi = n_Tr asks for).
struct MissingCell {
  octomap::point3d centre_o_m;
  std::optional<float> fused_log_odds;  ///< none: unknown in OT_F; otherwise free there, with this log-odds
  bool on_ground_plane = false;
  bool on_true_surface = false;
};

/// One object of the scene (or "away from every object"): its true cells and what each map found of them.
struct ObjectOutcome {
  std::string object;
  long long true_cells = 0, laser_hits = 0, fused_hits = 0, laser_false_alarms = 0, fused_false_alarms = 0;
};

/// A check of §4.6.2 on the end of the run.
struct ValidationCheck {
  std::string name;
  bool passed = false;
  std::string detail;
  bool sets_status = true;  ///< false: a failure is explained by a file, not an error of the run
};

struct ValidationRun {
  std::unique_ptr<octomap::OcTree> ot_t, ot_f;  ///< the laser-only map of every scan; the fused map at the end
  std::vector<IncrementCells> increments;       ///< OT_L,1:i and OT_F,1:i after every scan
  FusedMapStatistics fusion;
  OccupiedCells ot_t_cells, ot_f_cells;
  GroundSignal ground;
  TrueSurfaceCells truth;
  OccupiedCells ot_g;
  std::vector<DetectionRow> rows;  ///< Table 4.3 after every scan
  CeilingOutcome ceiling;
  std::vector<ObjectOutcome> objects;  ///< the scene's objects in its order, then the cells away from all
  std::vector<MissingCell> missing_laser_cells;
  std::vector<ValidationCheck> checks;

  const DetectionRow& end() const { return rows.back(); }
};

/// camera_step_px ≥ 1 and tree_height in [1, 16]: an InvalidArgument naming camera_step or tree_height
/// otherwise. A caller may check before it reads a dataset; validation_run checks again.
void require_validation_parameters(const ValidationParameters& parameters);

/// The dataset's truth: a FileError naming the dataset without one (validation needs the simulator's).
const dataset::Truth& required_truth(const dataset::Dataset& data);

/// The validation of §4.6.2 of the setup's dataset, whose truth shows scene (its scene file, loaded). The
/// dataset must have a truth (required_truth) and the scene a ground (a FileError naming the scene file's
/// objects); the parameters as require_validation_parameters says.
/// spec: ALG-validation-trees
ValidationRun validation_run(const FusionRunInputs& setup, const sim::Scene& scene, const ValidationParameters& settings,
                             const StageProgress& progress = {});

}  // namespace fovx
