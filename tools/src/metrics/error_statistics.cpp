#include "gvins/tools/error_statistics.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/error.h"

namespace gvins::tools {

double MomentAccumulator::mean() const { return n_ == 0 ? 0.0 : sum_ / static_cast<double>(n_); }

double MomentAccumulator::rmse() const { return n_ == 0 ? 0.0 : std::sqrt(sse_ / static_cast<double>(n_)); }

namespace {

// The statistics of `errors`, whose order is that of the sums; `sort` sorts a sequence of the same values (a copy,
// or `errors` itself once the sums are done) for the median.
template <class Sequence, class Sort>
ErrorStatistics statistics(const Sequence& errors, Sort sort) {
  ErrorStatistics s;
  s.n = errors.size();
  if (errors.empty()) return s;
  const double n = static_cast<double>(errors.size());
  MomentAccumulator m;
  for (double e : errors) m.add(e);
  s.min = m.min();
  s.max = m.max();
  s.mean = m.mean();
  s.sse = m.sse();
  s.rmse = m.rmse();
  // Two-pass variance: accurate also when the mean is large compared to the spread.
  double var = 0.0;
  for (double e : errors) var += (e - s.mean) * (e - s.mean);
  s.std = std::sqrt(var / n);
  const auto& sorted = sort();
  const std::size_t mid = sorted.size() / 2;
  s.median = sorted.size() % 2 == 1 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  return s;
}

}  // namespace

ErrorStatistics computeStatistics(const std::vector<double>& errors) {
  std::vector<double> sorted;
  return statistics(errors, [&]() -> const std::vector<double>& {
    sorted = errors;
    std::sort(sorted.begin(), sorted.end());
    return sorted;
  });
}

ErrorStatistics computeStatisticsInPlace(std::deque<double>& errors) {
  return statistics(errors, [&]() -> const std::deque<double>& {
    std::sort(errors.begin(), errors.end());
    return errors;
  });
}

double percentile(std::vector<double> values, double fraction) {
  GVINS_ASSERT(!values.empty() && fraction >= 0.0 && fraction <= 1.0, "percentile of an empty list or bad fraction");
  std::sort(values.begin(), values.end());
  const double rank = fraction * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  if (below + 1 >= values.size()) return values.back();
  const double w = rank - static_cast<double>(below);
  return values[below] + w * (values[below + 1] - values[below]);
}

}  // namespace gvins::tools
