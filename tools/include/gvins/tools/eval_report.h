#pragma once
/// Output of `gvins eval`: a human-readable table and hand-written JSON (doubles as %.17g, so they parse
/// back to the same bits).

#include <string>

#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

/// Aligned plain-text table of the results (ends with a newline).
std::string formatEvalTable(const EvalResult& result);

/// JSON object with the results (ends with a newline). Layout:
/// {"n_truth","n_est","n_matched","alignment":{"mode","scale","rotation":[9 row-major],"translation":[3]},
///  "ate_m":STATS,"are_deg":STATS,"attitude_deg":{"roll":STATS,"pitch":STATS,"yaw":STATS},
///  "position_unaligned_m":{"horizontal":STATS,"vertical":STATS},
///  "relative":[{"distance_m","pairs","rte_percent":STATS,"rre_deg":STATS,"trans_m":STATS}, ...],
///  "outages":{"rms_max_horizontal_m","intervals":[{"start_s","duration_s","n","max_horizontal_m",
///  "t_max_s","final_horizontal_m"}, ...]}}
/// with STATS = {"n","rmse","mean","median","std","min","max","sse"}; times are SOW (s).
std::string formatEvalJson(const EvalResult& result);

}  // namespace gvins::tools
