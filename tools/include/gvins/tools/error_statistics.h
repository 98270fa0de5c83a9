#pragma once
/// Summary statistics of an error vector: the union of evo's (core/metrics.py, with sse) and
/// rpg_trajectory_evaluation's (compute_statistics, with num_samples) statistics.

#include <cstddef>
#include <vector>

namespace gvins::tools {

/// Statistics of a list of errors (units of the errors). All zero when n == 0.
struct ErrorStatistics {
  std::size_t n = 0;    ///< number of samples
  double rmse = 0.0;    ///< sqrt(mean(e²))
  double mean = 0.0;    ///< mean(e)
  double median = 0.0;  ///< middle value; mean of the two middle values for even n (numpy.median)
  double std = 0.0;     ///< population standard deviation (ddof 0, numpy.std)
  double min = 0.0;     ///< smallest error
  double max = 0.0;     ///< largest error
  double sse = 0.0;     ///< Σ e²
};

/// Computes the statistics of `errors` (may be empty).
ErrorStatistics computeStatistics(const std::vector<double>& errors);

/// The `fraction` quantile (0..1) of `values` (not empty) by linear interpolation between the order statistics
/// at rank (n - 1) · fraction: Hyndman & Fan's definition 7, numpy.percentile's default. fraction 0.5 is the median.
double percentile(std::vector<double> values, double fraction);

}  // namespace gvins::tools
