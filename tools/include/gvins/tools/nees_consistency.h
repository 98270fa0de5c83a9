#pragma once
/// Consistency of an estimator over Monte Carlo runs: the NEES of each run at the same epochs, averaged over the
/// runs (ANEES) and checked against its chi-square acceptance interval (chi_square.h). Shared by
/// `gvins montecarlo` and the figures program (tests/bench/gins_figures.cpp).

#include <cstdint>
#include <vector>

namespace gvins::tools {

/// The NEES of one run: epochs (s since the scenario start, increasing) and the NEES at each.
struct NeesSeries {
  std::vector<double> time_s;
  std::vector<double> nees;
};

/// ANEES at the epochs every run has, with its bounds.
struct AneesReport {
  int dof = 0;               ///< dimension of the error (3 for position, 3 for attitude, 1 for heading)
  int runs = 0;              ///< runs averaged
  double confidence = 0.95;  ///< two-sided probability of the bounds
  double lower = 0.0;        ///< acceptance interval of the ANEES at one epoch (aneesBounds)
  double upper = 0.0;
  std::vector<double> time_s;            ///< the epochs common to all runs
  std::vector<double> anees;             ///< (1 / runs) Σ NEES at each epoch
  double mean = 0.0;                     ///< mean of `anees` over the epochs (ideal: dof)
  int inside = 0, below = 0, above = 0;  ///< epochs inside, below and above the bounds
};

/// Averages `runs` (at least one run with a NEES) at the epochs present in every run; epochs are matched to the
/// microsecond (the node times of the estimator are the same measurement stamps in every run). Runs without a
/// NEES are not allowed: leave them out. With no common epoch the report has no epochs.
AneesReport averageNees(const std::vector<NeesSeries>& runs, int dof, double confidence = 0.95);

}  // namespace gvins::tools
