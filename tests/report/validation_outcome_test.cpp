// The validation's paragraph, written from a hand-made summary: its numbers and only the reasons they show.
#include <catch2/catch.hpp>

#include "fovx/report/validation_outcome.hpp"

using json = nlohmann::ordered_json;

namespace {

json summary(long long n_pl, long long seen, double attainable, long long no_polygon) {
  return json{{"n_T", 100},
              {"end", {{"n_pl", n_pl}, {"s_f", {{"n_fa", 30}}}, {"g_f", {{"n_fa", 12}}}}},
              {"ceiling", {{"seen_plane", seen}, {"plane_beyond_ot_t", 500}, {"attainable_ratio", attainable}, {"achieved_ratio", 1.05}}},
              {"fusion", {{"sampling", {{"directions", 1000}, {"no_polygon", no_polygon}}}}},
              {"objects", json::array({{{"object", "ground (grass)"}, {"true_cells", 50}, {"laser_hits", 0}, {"fused_hits", 3}},
                                       {{"object", "box (plaster)"}, {"true_cells", 40}, {"laser_hits", 0}, {"fused_hits", 0}},
                                       {{"object", "cylinder (post)"}, {"true_cells", 8}, {"laser_hits", 2}, {"fused_hits", 2}}})}};
}

}  // namespace

TEST_CASE("the validation paragraph gives the run's numbers and the reasons they show", "[report][analytic]") {
  const std::string capped = fovx::report::validation_outcome_text(summary(5, 40, 1.4, 950));
  CHECK_THAT(capped, Catch::Contains("added 5 cells of the ground plane to the laser's 100: 12.5 % of the 40 plane cells"));
  CHECK_THAT(capped, Catch::Contains("reached 1.05 where a perfect fusion of this flight would reach 1.40"));
  CHECK_THAT(capped, Catch::Contains("30 occupied cells that OT_S does not (false alarms), 12 cells on no true surface"));
  CHECK_THAT(capped, Catch::Contains("Even a perfect fusion stays below the dissertation's ratio on this flight: of the 500 plane "
                                     "cells beyond the laser's map the camera saw 40."));
  CHECK_THAT(capped, Catch::Contains("held 5.0 % of the directions sampled, so little of the image became"));
  CHECK_THAT(capped, Catch::Contains("more false cells than true ones"));
  CHECK_THAT(capped, Catch::Contains("No laser beam reached box (plaster) (0 of 40 cells in the fused map)"));
  CHECK_THAT(capped, !Catch::Contains("ground (grass) ("));
  CHECK_THAT(capped, !Catch::Contains("cylinder"));
  // Half the directions in polygons: the share is said, not called little.
  CHECK_THAT(fovx::report::validation_outcome_text(summary(5, 40, 1.4, 500)), Catch::Contains("held 50.0 % of the directions sampled."));
  // A scene with room, most of it reached, more true cells than false: none of those reasons.
  const std::string open = fovx::report::validation_outcome_text(summary(300, 400, 5.0, 100));
  CHECK_THAT(open, !Catch::Contains("perfect fusion stays below"));
  CHECK_THAT(open, !Catch::Contains("not reached"));
  CHECK_THAT(open, !Catch::Contains("more false cells"));
}

TEST_CASE("a summary without the validation's keys is refused naming the key", "[report][analytic]") {
  json s = summary(5, 40, 1.4, 950);
  s.erase("ceiling");
  CHECK_THROWS_WITH(fovx::report::validation_outcome_text(s), Catch::Contains("ceiling"));
  s = summary(5, 40, 1.4, 950);
  s["end"]["n_pl"] = "many";
  CHECK_THROWS_WITH(fovx::report::validation_outcome_text(s), Catch::Contains("end/n_pl"));
}
