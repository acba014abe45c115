#pragma once
// spec: EQ-2.52, EQ-2.53, ALG-concavity-thresholds (spec/2.4-segmentation.md) — Canny thresholds from
// the concavities of a histogram (Rosenfeld & de la Torre).

#include <opencv2/core.hpp>
#include <vector>

namespace fovx {

/// A histogram: counts per integer bin g = 0, 1, …
using Histogram = std::vector<double>;

/// The occupied range [g_s, g_e]: the smallest and largest bins with a non-zero count.
struct OccupiedRange {
  int g_s = 0;
  int g_e = 0;
};
OccupiedRange occupied_range(const Histogram& h);

/// The upper convex hull h̄(g) of the histogram over [g_s, g_e], interpolated linearly between its
/// vertices (0 outside the occupied range).
/// spec: EQ-2.52
std::vector<double> upper_convex_hull(const Histogram& h);

/// The concavity depth k(g) = h̄(g) − h(g) (0 outside the occupied range).
/// spec: EQ-2.52
std::vector<double> concavity_depth(const Histogram& h);

/// The balance E(g) = (Σ_{j=g_s}^{g−1} h(j))·(Σ_{i=g+1}^{g_e} h(i)) of eq. 2.53.
/// spec: EQ-2.53
std::vector<double> balance(const Histogram& h);

/// Which histogram the thresholds are taken from (ERR-2.20).
enum class ThresholdHistogram {
  gradient_magnitude,  ///< the default: the values the thresholds are compared with
  grey_level,          ///< the input image, as §2.4.2 prints it
};

/// Rule parameters; the defaults are the spec's.
struct ConcavityRule {
  double min_relative_balance = 0.05;  ///< candidates with E(g) < this · max E are rejected
  double low_ratio = 0.4;              ///< T_l = low_ratio · T_h, in [1/3, 1/2]
};

/// The thresholds and how they were found.
struct ConcavityThresholds {
  double low = 0.0;
  double high = 0.0;
  double balance_at_high = 0.0;  ///< E(T_h)
  enum class Source { deepest_concavity, median_fallback, single_bin } source = Source::deepest_concavity;
};

/// "deepest_concavity", "median_fallback" or "single_bin".
const char* source_name(ConcavityThresholds::Source source);

/// T_h = the g in (g_s, g_e) with the deepest concavity among those with E(g) ≥ min_relative_balance·max E
/// (smallest g on ties); if none has k > 0, the histogram's median bin; with one occupied bin g, max(g, 1).
/// T_l = low_ratio·T_h.
/// spec: ALG-concavity-thresholds
ConcavityThresholds concavity_thresholds(const Histogram& h, const ConcavityRule& rule = {});

/// The histogram with unit bins of a grey image (CV_8U: 256 bins) or of a non-negative CV_64F magnitude
/// image (bin ⌊m⌋, as many bins as needed).
/// spec: ALG-concavity-thresholds
Histogram unit_bin_histogram(const cv::Mat& image);

}  // namespace fovx
