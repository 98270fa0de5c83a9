#pragma once
/// Summary statistics of an error vector: the union of evo's (core/metrics.py, with sse) and
/// rpg_trajectory_evaluation's (compute_statistics, with num_samples) statistics.

#include <cstddef>
#include <deque>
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

/// The running moments of computeStatistics (count, Σe, Σe², min, max), for errors that arrive one at a time and
/// are not kept (the streaming scorer, gins_run_scorer.h): computeStatistics adds its errors through it, so the
/// mean and RMSE of both are the same numbers, bit for bit, for the same errors in the same order.
class MomentAccumulator {
 public:
  void add(double e) {
    if (n_ == 0) min_ = max_ = e;
    sum_ += e;
    sse_ += e * e;
    min_ = e < min_ ? e : min_;
    max_ = e > max_ ? e : max_;
    ++n_;
  }
  std::size_t n() const { return n_; }
  double sum() const { return sum_; }
  double sse() const { return sse_; }
  double min() const { return min_; }
  double max() const { return max_; }
  double mean() const;  ///< Σe / n (0 when n == 0)
  double rmse() const;  ///< sqrt(Σe² / n) (0 when n == 0)

 private:
  std::size_t n_ = 0;
  double sum_ = 0.0, sse_ = 0.0, min_ = 0.0, max_ = 0.0;
};

/// Computes the statistics of `errors` (may be empty).
ErrorStatistics computeStatistics(const std::vector<double>& errors);

/// computeStatistics of `errors` (the same numbers, bit for bit) for a long series not needed afterwards: sorts it in
/// place for the median instead of sorting a copy, so that the statistics take no memory beyond the series
/// (StreamedEvaluation, streamed_evaluation.h). `errors` is left sorted.
ErrorStatistics computeStatisticsInPlace(std::deque<double>& errors);

/// The `fraction` quantile (0..1) of `values` (not empty) by linear interpolation between the order statistics
/// at rank (n - 1) · fraction: Hyndman & Fan's definition 7, numpy.percentile's default. fraction 0.5 is the median.
double percentile(std::vector<double> values, double fraction);

}  // namespace gvins::tools
