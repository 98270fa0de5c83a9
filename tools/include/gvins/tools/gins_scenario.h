#pragma once
/// A simulated GNSS/INS run in-process (simulate, run, compare with the truth without alignment): shared by
/// the scenario tests and the figures program (tests/bench/gins_figures.cpp).

#include "gvins/simulator/scenario.h"
#include "gvins/tools/gins_runner.h"

namespace gvins::tools {

/// Accuracy of one run against the simulator truth. RMS values exclude GNSS outages and the first `skip_s`.
struct GinsSeedFigures {
  double horiz_rms_m = 0.0;
  double roll_rms_deg = 0.0;
  double pitch_rms_deg = 0.0;
  double yaw_rms_deg = 0.0;
  double outage_drift_rms_m = 0.0;  ///< RMS over outages of the maximum horizontal error inside each
  int outages = 0;                  ///< outages that fell inside the estimator output
  double real_time_factor = 0.0;    ///< data seconds per processing second
  /// NEES of the newest node after each optimization (position and attitude, 3 DoF each), when the config
  /// asked for covariances; times in s since the scenario start. Outage nodes included.
  std::vector<double> nees_time_s, nees_pos, nees_att;
  /// 1-DoF NEES of the heading alone: the w-frame vertical component of the attitude error (ideal mean 1).
  std::vector<double> nees_yaw;
  GinsRunResult run;
};

/// Estimator configuration the scenario implies: its origin, assumed IMU noise, lever arms.
GinsConfig ginsConfigForScenario(const sim::Scenario& sc);

/// Simulates `sc`, runs the estimator with `config` in-process and evaluates it.
GinsSeedFigures runGinsScenario(const sim::Scenario& sc, const GinsConfig& config, double skip_s = 0.0);

}  // namespace gvins::tools
