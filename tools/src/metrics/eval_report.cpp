#include "gvins/tools/eval_report.h"

#include <cstdio>
#include <string>

namespace gvins::tools {

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

std::string num(double v) { return fmt("%.17g", v); }

double sow(TimeNs t) { return toWeekSow(t).sow; }

void appendStats(std::string& s, const ErrorStatistics& st) {
  s += "{\"n\":" + std::to_string(st.n) + ",\"rmse\":" + num(st.rmse) + ",\"mean\":" + num(st.mean) +
       ",\"median\":" + num(st.median) + ",\"std\":" + num(st.std) + ",\"min\":" + num(st.min) +
       ",\"max\":" + num(st.max) + ",\"sse\":" + num(st.sse) + "}";
}

void appendRow(std::string& s, const char* label, const ErrorStatistics& st) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%-22s %6zu %11.6f %11.6f %11.6f %11.6f %11.6f %11.6f\n", label, st.n, st.rmse,
                st.mean, st.median, st.std, st.min, st.max);
  s += buf;
}

void appendRelativeRows(std::string& s, const std::vector<RelativeErrorAtDistance>& rels, const char* tag) {
  for (const RelativeErrorAtDistance& rel : rels) {
    char label[64];
    std::snprintf(label, sizeof(label), "RTE%s %g m (%%)", tag, rel.distance_m);
    appendRow(s, label, rel.rte_percent);
    std::snprintf(label, sizeof(label), "RRE%s %g m (deg)", tag, rel.distance_m);
    appendRow(s, label, rel.rre_deg);
  }
}

void appendRelativeJson(std::string& s, const std::vector<RelativeErrorAtDistance>& rels) {
  s += "[";
  for (std::size_t k = 0; k < rels.size(); ++k) {
    const RelativeErrorAtDistance& rel = rels[k];
    if (k > 0) s += ",";
    s += "{\"distance_m\":" + num(rel.distance_m) + ",\"pairs\":" + std::to_string(rel.rte_percent.n) +
         ",\"rte_percent\":";
    appendStats(s, rel.rte_percent);
    s += ",\"rre_deg\":";
    appendStats(s, rel.rre_deg);
    s += ",\"trans_m\":";
    appendStats(s, rel.trans_stats_m);
    s += "}";
  }
  s += "]";
}

}  // namespace

std::string formatEvalTable(const EvalResult& r) {
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "poses: truth %zu, estimate %zu, associated %zu; alignment %s", r.n_truth, r.n_est,
                r.n_matched, alignmentModeName(r.alignment));
  s += buf;
  if (r.alignment == AlignmentMode::kSim3) s += " (scale " + fmt("%.9f", r.transform.scale) + ")";
  s += "\n\n";
  std::snprintf(buf, sizeof(buf), "%-22s %6s %11s %11s %11s %11s %11s %11s\n", "metric", "n", "rmse", "mean", "median",
                "std", "min", "max");
  s += buf;
  appendRow(s, "ATE (m)", r.ate_m);
  appendRow(s, "ARE (deg)", r.are_deg);
  appendRow(s, "roll error (deg)", r.attitude.roll);
  appendRow(s, "pitch error (deg)", r.attitude.pitch);
  appendRow(s, "yaw error (deg)", r.attitude.yaw);
  appendRow(s, "horiz. unaligned (m)", r.position_unaligned.horizontal);
  appendRow(s, "vert. unaligned (m)", r.position_unaligned.vertical);
  appendRelativeRows(s, r.relative, "");
  if (!r.relative_evo_consecutive.empty()) {
    s += "\nevo default RPE (consecutive pairs along the estimate path, each >= d; % of nominal d)\n";
    appendRelativeRows(s, r.relative_evo_consecutive, " evo");
  }
  if (!r.outages.outages.empty()) {
    s += "\noutage drift (no alignment)\n";
    std::snprintf(buf, sizeof(buf), "%-16s %10s %6s %12s %14s %12s\n", "start (SOW s)", "length (s)", "n",
                  "max horiz (m)", "at (SOW s)", "final (m)");
    s += buf;
    for (const OutageDrift& d : r.outages.outages) {
      std::snprintf(buf, sizeof(buf), "%-16.3f %10.3f %6zu %12.6f %14.3f %12.6f\n", sow(d.interval.start),
                    nsToSeconds(d.interval.duration), d.n, d.max_horizontal_m, sow(d.t_max), d.final_horizontal_m);
      s += buf;
    }
    std::snprintf(buf, sizeof(buf), "RMS of the per-outage maxima: %.6f m\n", r.outages.rms_max_horizontal_m);
    s += buf;
  }
  return s;
}

std::string formatEvalJson(const EvalResult& r) {
  std::string s = "{";
  s += "\"n_truth\":" + std::to_string(r.n_truth) + ",\"n_est\":" + std::to_string(r.n_est) +
       ",\"n_matched\":" + std::to_string(r.n_matched);
  s += ",\"alignment\":{\"mode\":\"" + std::string(alignmentModeName(r.alignment)) +
       "\",\"scale\":" + num(r.transform.scale) + ",\"rotation\":[";
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      if (row + col > 0) s += ",";
      s += num(r.transform.R(row, col));
    }
  }
  s += "],\"translation\":[" + num(r.transform.t.x()) + "," + num(r.transform.t.y()) + "," + num(r.transform.t.z()) +
       "]}";
  s += ",\"ate_m\":";
  appendStats(s, r.ate_m);
  s += ",\"are_deg\":";
  appendStats(s, r.are_deg);
  s += ",\"attitude_deg\":{\"roll\":";
  appendStats(s, r.attitude.roll);
  s += ",\"pitch\":";
  appendStats(s, r.attitude.pitch);
  s += ",\"yaw\":";
  appendStats(s, r.attitude.yaw);
  s += "},\"position_unaligned_m\":{\"horizontal\":";
  appendStats(s, r.position_unaligned.horizontal);
  s += ",\"vertical\":";
  appendStats(s, r.position_unaligned.vertical);
  s += "},\"relative\":";
  appendRelativeJson(s, r.relative);
  s += ",\"relative_evo_consecutive\":";
  appendRelativeJson(s, r.relative_evo_consecutive);
  s += ",\"outages\":{\"rms_max_horizontal_m\":" + num(r.outages.rms_max_horizontal_m) + ",\"intervals\":[";
  for (std::size_t k = 0; k < r.outages.outages.size(); ++k) {
    const OutageDrift& d = r.outages.outages[k];
    if (k > 0) s += ",";
    s += "{\"start_s\":" + num(sow(d.interval.start)) + ",\"duration_s\":" + num(nsToSeconds(d.interval.duration)) +
         ",\"n\":" + std::to_string(d.n) + ",\"max_horizontal_m\":" + num(d.max_horizontal_m) +
         ",\"t_max_s\":" + num(sow(d.t_max)) + ",\"final_horizontal_m\":" + num(d.final_horizontal_m) + "}";
  }
  s += "]}}\n";
  return s;
}

}  // namespace gvins::tools
