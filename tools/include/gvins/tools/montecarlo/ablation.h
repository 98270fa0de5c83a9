#pragma once
/// Ablations of a Monte Carlo study (`gvins montecarlo --outages ... --odometer off ...`): changes to the
/// scenario (what is simulated) or to the run configuration (what the estimator does), applied to every seed.

#include <optional>
#include <string>

#include "gvins/simulator/scenario.h"
#include "gvins/tools/run_config.h"

namespace gvins::tools::montecarlo {

/// What differs from the scenario and the configuration as given. Defaults change nothing.
struct StudyAblation {
  /// GNSS outages replacing the scenario's: "" keeps the scenario's, "none" removes them, "START:LENGTH:PERIOD"
  /// (s; PERIOD 0: one outage) schedules them from START s after the scenario start.
  std::string outages;
  std::optional<bool> odometer;        ///< estimator uses the odometer (on needs one in the scenario)
  std::optional<bool> earth_rotation;  ///< Earth rotation in mechanization and preintegration
  std::optional<bool> ins_aiding;      ///< INS prediction of the feature flow in tracking (camera modes)
  /// Multiplies every IMU noise σ (white noise, bias instability, random walk, turn-on bias) of the simulated
  /// sensor and of what the estimator is told: a better or worse IMU, still consistently modelled.
  double noise_scale = 1.0;
  /// Multiplies the simulated sensor's IMU noise only: truth / assumed mismatch (> 1: the estimator is optimistic).
  double truth_noise_scale = 1.0;

  bool operator==(const StudyAblation&) const = default;
};

/// Checks the values (InputError naming `source` and the option): outage schedule syntax, scales > 0.
void validateAblation(const StudyAblation& a, const std::string& source);

/// The scenario changes: outages and noise scales. `sc.file` names the scenario in errors (odometer on without one).
void applyAblation(const StudyAblation& a, sim::Scenario* sc);

/// The configuration changes: odometer, Earth rotation, INS aiding. Call after applyMode.
void applyAblation(const StudyAblation& a, RunConfig* rc);

/// One line listing the changes ("none" when there are none), for the report.
std::string describeAblation(const StudyAblation& a);

}  // namespace gvins::tools::montecarlo
