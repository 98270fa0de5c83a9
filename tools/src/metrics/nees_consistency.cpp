#include "gvins/tools/nees_consistency.h"

#include <cmath>
#include <map>

#include "gvins/common/error.h"
#include "gvins/tools/chi_square.h"

namespace gvins::tools {

AneesReport averageNees(const std::vector<NeesSeries>& runs, int dof, double confidence) {
  GVINS_ASSERT(!runs.empty(), "averageNees needs at least one run");
  AneesReport r;
  r.dof = dof;
  r.runs = static_cast<int>(runs.size());
  r.confidence = confidence;
  const AneesBounds b = aneesBounds(dof, r.runs, confidence);
  r.lower = b.lower;
  r.upper = b.upper;
  // Per epoch (µs key): how many runs have it and the sum of their NEES, summed in run order (deterministic).
  std::map<long long, std::pair<int, double>> epochs;
  for (const NeesSeries& run : runs) {
    GVINS_ASSERT(run.time_s.size() == run.nees.size(), "NEES series with unequal lengths");
    for (size_t i = 0; i < run.nees.size(); ++i) {
      auto& e = epochs[std::llround(run.time_s[i] * 1e6)];
      ++e.first;
      e.second += run.nees[i];
    }
  }
  double sum = 0.0;
  for (const auto& [key, e] : epochs) {
    if (e.first != r.runs) continue;
    const double anees = e.second / r.runs;
    r.time_s.push_back(static_cast<double>(key) * 1e-6);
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

}  // namespace gvins::tools
