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

/// The ANEES added up one run at a time, so that a caller holds one run's NEES at a time (the Monte Carlo
/// aggregation: a seed of a day-long log has 86,400 epochs per quantity). Holds, per epoch seen in any run so
/// far, its count and sum (24 bytes), sorted by epoch. averageNees is this accumulator run over a vector, so
/// the two give the same bits.
class AneesAccumulator {
 public:
  /// Adds a run (time_s and nees of equal length; any order of epochs).
  void add(const NeesSeries& run);
  /// Runs added so far.
  int runs() const { return runs_; }
  /// The report over the runs added (at least one).
  AneesReport report(int dof, double confidence = 0.95) const;

 private:
  struct Epoch {
    long long key_us;  ///< the epoch to the microsecond
    int count;         ///< samples at this epoch over the runs so far
    double sum;        ///< their NEES, summed in run order (and in series order within a run)
  };
  std::vector<Epoch> epochs_;  ///< increasing key_us
  int runs_ = 0;
};

/// Averages `runs` (at least one run with a NEES) at the epochs present in every run; epochs are matched to the
/// microsecond (the node times of the estimator are the same measurement stamps in every run). Runs without a
/// NEES are not allowed: leave them out. With no common epoch the report has no epochs.
AneesReport averageNees(const std::vector<NeesSeries>& runs, int dof, double confidence = 0.95);

}  // namespace gvins::tools
