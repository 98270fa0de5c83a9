#include "gvins/tools/nees_consistency.h"

#include <cmath>
#include <algorithm>
#include <utility>

#include "gvins/common/error.h"
#include "gvins/tools/chi_square.h"

namespace gvins::tools {

void AneesAccumulator::add(const NeesSeries& run) {
  GVINS_ASSERT(run.time_s.size() == run.nees.size(), "NEES series with unequal lengths");
  // The run's samples by epoch; a stable sort keeps a repeated epoch's samples in series order, which is the
  // order they are summed in.
  std::vector<std::pair<long long, double>> samples(run.nees.size());
  for (size_t i = 0; i < run.nees.size(); ++i) samples[i] = {std::llround(run.time_s[i] * 1e6), run.nees[i]};
  if (!std::is_sorted(samples.begin(), samples.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; })) {
    std::stable_sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  std::vector<Epoch> merged;
  merged.reserve(epochs_.size() + samples.size());
  size_t i = 0;
  for (const auto& [key, nees] : samples) {
    while (i < epochs_.size() && epochs_[i].key_us < key) merged.push_back(epochs_[i++]);
    if (merged.empty() || merged.back().key_us != key) {
      if (i < epochs_.size() && epochs_[i].key_us == key) {
        merged.push_back(epochs_[i++]);
      } else {
        merged.push_back({key, 0, 0.0});  // a new epoch starts from 0 + nees, as a fresh sum would
      }
    }
    ++merged.back().count;
    merged.back().sum += nees;
  }
  while (i < epochs_.size()) merged.push_back(epochs_[i++]);
  epochs_ = std::move(merged);
  ++runs_;
}

AneesReport AneesAccumulator::report(int dof, double confidence) const {
  GVINS_ASSERT(runs_ > 0, "averageNees needs at least one run");
  AneesReport r;
  r.dof = dof;
  r.runs = runs_;
  r.confidence = confidence;
  const AneesBounds b = aneesBounds(dof, r.runs, confidence);
  r.lower = b.lower;
  r.upper = b.upper;
  double sum = 0.0;
  for (const Epoch& e : epochs_) {
    if (e.count != r.runs) continue;
    const double anees = e.sum / r.runs;
    r.time_s.push_back(static_cast<double>(e.key_us) * 1e-6);
    r.anees.push_back(anees);
    sum += anees;
    if (anees < r.lower)
      ++r.below;
    else if (anees > r.upper)
      ++r.above;
    else
      ++r.inside;
  }
  r.mean = r.anees.empty() ? 0.0 : sum / static_cast<double>(r.anees.size());
  return r;
}

AneesReport averageNees(const std::vector<NeesSeries>& runs, int dof, double confidence) {
  GVINS_ASSERT(!runs.empty(), "averageNees needs at least one run");
  AneesAccumulator acc;
  for (const NeesSeries& run : runs) acc.add(run);
  return acc.report(dof, confidence);
}

}  // namespace gvins::tools
