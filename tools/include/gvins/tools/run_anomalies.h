#pragma once
/// The faults a run met in its data and survived, as one list: what a script or a study needs to tell a clean
/// run from one whose result may be degraded, without parsing every counter of the summary.

#include <string>
#include <vector>

#include "gvins/estimator/gins_config.h"
#include "gvins/tools/gins_runner.h"

namespace gvins::tools {

/// One line per kind of fault, e.g. "imu.txt: 3 imu_gap (records skipped or adjusted at reading)",
/// "IMU: 1 gap with lost increments (1.000 s)", "GNSS: 2 outliers rejected", "re-initialized 1 time(s)".
/// Empty for a run on clean data. Normal operation is not a fault: the chi-square down-weighting of GNSS and of
/// reprojections, keyframe decisions (also a keyframe dropped because a negative td put it before the newest
/// node), fixes outside the IMU span.
std::vector<std::string> runAnomalies(const GinsRunResult& result, const GinsConfig& config);

/// "anomalies: none" or "anomalies: N: a; b; ..." (the summary line, without prefix or newline).
std::string formatAnomalies(const std::vector<std::string>& anomalies);

}  // namespace gvins::tools
