#include "fovx/edges/histogram_concavity.hpp"

#include <algorithm>
#include <cmath>

#include "fovx/core/index.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

void require_histogram(const Histogram& h) {
  if (h.empty()) throw InvalidArgument("h", "is empty");
  for (double count : h) {
    require_non_negative(count, "h");
  }
  if (std::all_of(h.begin(), h.end(), [](double c) { return c == 0.0; })) throw InvalidArgument("h", "has no counts");
}

// Cross product of (b − a) and (c − a): ≥ 0 when b lies on or below the chord a–c.
double turn(int ax, double ay, int bx, double by, int cx, double cy) { return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax); }

}  // namespace

OccupiedRange occupied_range(const Histogram& h) {
  require_histogram(h);
  int g_s = 0, g_e = static_cast<int>(h.size()) - 1;
  while (h[to_index(g_s)] == 0.0) ++g_s;
  while (h[to_index(g_e)] == 0.0) --g_e;
  return {g_s, g_e};
}

std::vector<double> upper_convex_hull(const Histogram& h) {
  const OccupiedRange r = occupied_range(h);
  std::vector<int> vertices;  // monotone chain, keeping right turns only
  for (int g = r.g_s; g <= r.g_e; ++g) {
    while (vertices.size() >= 2) {
      const int a = vertices[vertices.size() - 2], b = vertices.back();
      if (turn(a, h[to_index(a)], b, h[to_index(b)], g, h[to_index(g)]) < 0.0) break;
      vertices.pop_back();
    }
    vertices.push_back(g);
  }
  std::vector<double> hull(h.size(), 0.0);
  for (std::size_t i = 0; i + 1 < vertices.size(); ++i) {
    const int a = vertices[i], b = vertices[i + 1];
    for (int g = a; g <= b; ++g)
      hull[to_index(g)] = h[to_index(a)] + (h[to_index(b)] - h[to_index(a)]) * (g - a) / static_cast<double>(b - a);
  }
  hull[to_index(vertices.back())] = h[to_index(vertices.back())];
  return hull;
}

std::vector<double> concavity_depth(const Histogram& h) {
  const std::vector<double> hull = upper_convex_hull(h);
  const OccupiedRange r = occupied_range(h);
  std::vector<double> k(h.size(), 0.0);
  for (int g = r.g_s; g <= r.g_e; ++g) k[to_index(g)] = std::max(0.0, hull[to_index(g)] - h[to_index(g)]);
  return k;
}

std::vector<double> balance(const Histogram& h) {
  const OccupiedRange r = occupied_range(h);
  double total = 0.0;
  for (double c : h) total += c;
  std::vector<double> e(h.size(), 0.0);
  double below = 0.0;
  for (int g = r.g_s; g <= r.g_e; ++g) {
    const double above = total - below - h[to_index(g)];
    e[to_index(g)] = below * above;
    below += h[to_index(g)];
  }
  e[to_index(r.g_s)] = 0.0;  // the sums are empty there; rounding must not say otherwise
  e[to_index(r.g_e)] = 0.0;
  return e;
}

const char* source_name(ConcavityThresholds::Source source) {
  switch (source) {
    case ConcavityThresholds::Source::deepest_concavity: return "deepest_concavity";
    case ConcavityThresholds::Source::median_fallback: return "median_fallback";
    case ConcavityThresholds::Source::single_bin: return "single_bin";
  }
  return "";
}

ConcavityThresholds concavity_thresholds(const Histogram& h, const ConcavityRule& rule) {
  require_in_range(rule.min_relative_balance, 0.0, 1.0, "min_relative_balance");
  require_in_range(rule.low_ratio, 1.0 / 3.0, 0.5, "low_ratio");
  const OccupiedRange r = occupied_range(h);
  ConcavityThresholds t;
  if (r.g_s == r.g_e) {
    // One strength only: it is the threshold, so uniform ridges stay edges; never below 1, so a
    // ridge-free image (its single bin is 0) gives none.
    t.high = std::max(r.g_e, 1);
    t.source = ConcavityThresholds::Source::single_bin;
  } else {
    const std::vector<double> k = concavity_depth(h), e = balance(h);
    const double e_max = *std::max_element(e.begin(), e.end());
    int best = -1;
    for (int g = r.g_s + 1; g < r.g_e; ++g) {
      if (k[to_index(g)] > 0.0 && e[to_index(g)] >= rule.min_relative_balance * e_max && (best < 0 || k[to_index(g)] > k[to_index(best)]))
        best = g;
    }
    if (best < 0) {
      double total = 0.0, below = 0.0;
      for (double c : h) total += c;
      best = r.g_s;
      while (below + h[to_index(best)] < 0.5 * total) below += h[to_index(best++)];
      t.source = ConcavityThresholds::Source::median_fallback;
    }
    t.high = best;
    t.balance_at_high = e[to_index(best)];
  }
  t.low = rule.low_ratio * t.high;
  return t;
}

Histogram unit_bin_histogram(const cv::Mat& image) {
  if (image.empty() || image.channels() != 1) throw InvalidArgument("image", "must be a non-empty single-channel image");
  if (image.type() == CV_8U) {
    Histogram h(256, 0.0);
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) h[image.at<uchar>(v, u)] += 1.0;
    }
    return h;
  }
  if (image.type() != CV_64F) throw InvalidArgument("image", "must be CV_8U (grey levels) or CV_64F (magnitudes)");
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(image, &lo, &hi);
  if (!cv::checkRange(image) || lo < 0.0) throw InvalidArgument("image", "magnitudes must be finite and >= 0");
  if (hi >= 1e7) throw InvalidArgument("image", "magnitudes of 1e7 and more need coarser than unit bins");
  Histogram h(static_cast<std::size_t>(std::floor(hi)) + 1, 0.0);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) h[static_cast<std::size_t>(std::floor(image.at<double>(v, u)))] += 1.0;
  }
  return h;
}

}  // namespace fovx
