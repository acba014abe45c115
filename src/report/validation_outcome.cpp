#include "fovx/report/validation_outcome.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "fovx/core/invalid_argument.hpp"

namespace fovx::report {
namespace {

using json = nlohmann::ordered_json;

constexpr double kPrintedRatio = 2.4;  // d'_S,F / d'_T,F at the end of the print's flight (§4.6.2)

const json& member(const json& object, const std::string& key, const std::string& path) {
  if (!object.is_object() || !object.contains(key)) throw InvalidArgument(path + key, "is missing from the validation summary");
  return object[key];
}

long long count_at(const json& object, const std::string& key, const std::string& path) {
  const json& v = member(object, key, path);
  if (!v.is_number_integer()) throw InvalidArgument(path + key, "must be a whole number");
  return v.get<long long>();
}

double number_at(const json& object, const std::string& key, const std::string& path) {
  const json& v = member(object, key, path);
  if (!v.is_number()) throw InvalidArgument(path + key, "must be a number");
  return v.get<double>();
}

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string percent(double share) { return fixed(100.0 * share, 1) + " %"; }

// The objects (not the ground) that hold true cells and that no laser beam reached.
std::vector<std::string> unreached_objects(const json& summary) {
  std::vector<std::string> names;
  for (const json& o : member(summary, "objects", "")) {
    const std::string name = member(o, "object", "objects/").get<std::string>();
    if (name.rfind("ground", 0) == 0 || name.rfind("away from", 0) == 0) continue;
    if (count_at(o, "true_cells", "objects/") > 0 && count_at(o, "laser_hits", "objects/") == 0) {
      names.push_back(name + " (" + std::to_string(count_at(o, "fused_hits", "objects/")) + " of " +
                      std::to_string(count_at(o, "true_cells", "objects/")) + " cells in the fused map)");
    }
  }
  return names;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string text;
  for (std::size_t k = 0; k < parts.size(); ++k) text += (k == 0 ? "" : k + 1 == parts.size() ? " and " : ", ") + parts[k];
  return text;
}

}  // namespace

std::string validation_outcome_text(const json& summary) {
  const json& end = member(summary, "end", "");
  const json& ceiling = member(summary, "ceiling", "");
  const long long n_t = count_at(summary, "n_T", ""), n_pl = count_at(end, "n_pl", "end/");
  const long long false_alarms = count_at(member(end, "s_f", "end/"), "n_fa", "end/s_f/");
  const long long off_truth = count_at(member(end, "g_f", "end/"), "n_fa", "end/g_f/");
  const long long seen = count_at(ceiling, "seen_plane", "ceiling/"), beyond = count_at(ceiling, "plane_beyond_ot_t", "ceiling/");
  const double attainable = number_at(ceiling, "attainable_ratio", "ceiling/"), achieved = number_at(ceiling, "achieved_ratio", "ceiling/");
  std::string text = "The fused map added " + std::to_string(n_pl) + " cells of the ground plane to the laser's " + std::to_string(n_t);
  if (seen > 0) {
    text += ": " + percent(static_cast<double>(n_pl) / static_cast<double>(seen)) + " of the " + std::to_string(seen) +
            " plane cells beyond them that the camera saw";
  }
  text += ". d'_S,F/d'_T,F reached " + fixed(achieved, 2) + " where a perfect fusion of this flight would reach " + fixed(attainable, 2) +
          " (the dissertation: " + fixed(kPrintedRatio, 1) + "). It holds " + std::to_string(false_alarms) +
          " occupied cells that OT_S does not (false alarms), " + std::to_string(off_truth) + " cells on no true surface.";
  if (attainable < kPrintedRatio) {
    text += " Even a perfect fusion stays below the dissertation's ratio on this flight: of the " + std::to_string(beyond) +
            " plane cells beyond the laser's map the camera saw " + std::to_string(seen) + ".";
  }
  const json& sampling = member(member(summary, "fusion", ""), "sampling", "fusion/");
  const double directions = number_at(sampling, "directions", "fusion/sampling/");
  if (seen > 0 && 2 * n_pl < seen && directions > 0.0) {
    const double covered = 1.0 - number_at(sampling, "no_polygon", "fusion/sampling/") / directions;
    text += " Most of what the camera saw was not reached: the snapshots' polygons held " + percent(covered) + " of the directions sampled";
    text += covered < 0.2 ? ", so little of the image became approximated points." : ".";
  }
  if (false_alarms > n_pl) text += " It added more false cells than true ones.";
  if (const std::vector<std::string> unreached = unreached_objects(summary); !unreached.empty()) {
    text += " No laser beam reached " + joined(unreached) + ": without a laser seed the extension has no plane to draw them on.";
  }
  return text;
}

}  // namespace fovx::report
