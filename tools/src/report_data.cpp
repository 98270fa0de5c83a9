#include "gvins/tools/report_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/tools/eval_report.h"
#include "gvins/tools/json_text.h"
#include "gvins/tools/output_files.h"
#include "gvins/tools/pose_nees.h"

namespace gvins::tools {

namespace {

/// CSV numbers: 9 significant digits (0.01 mm at 10 km, far below any error shown), "nan" for absent values.
std::string csv(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// Appends ",value" (one CSV cell). Written out because `"," + std::string` trips g++ 12's -Wrestrict.
void cell(std::string& s, double v) {
  s += ',';
  s += csv(v);
}

/// Times: SOW and seconds since the report's zero, to the microsecond (IMU stamps are at most that fine).
std::string csvTime(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", s);
  return buf;
}


/// Markdown table cells must not break the row.
std::string mdCell(const std::string& s) {
  std::string o;
  for (const char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

std::string fixed(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

const char* fixStateName(GnssFixState s) {
  switch (s) {
    case GnssFixState::kNone:
      return "none";
    case GnssFixState::kSingle:
      return "single";
    case GnssFixState::kFloat:
      return "float";
    case GnssFixState::kFixed:
      return "fixed";
  }
  return "none";
}

char frameTypeLetter(FrameType t) {
  switch (t) {
    case FrameType::kKeyframe:
      return 'K';
    case FrameType::kObservation:
      return 'O';
    case FrameType::kNone:
      return 'T';
  }
  return 'T';
}

/// The associated truth, the estimate and the estimate aligned as the absolute errors use it.
struct AssociatedPoses {
  std::vector<StampedPose> truth, est, aligned;
};

AssociatedPoses associatedPoses(const ReportInput& in) {
  const Association a = associate(in.truth, in.est, in.options.association);
  AssociatedPoses p;
  p.truth = selectPoses(in.truth, a.truth_index);
  p.est = selectPoses(in.est, a.est_index);
  p.aligned = applyAlignment(in.result.transform, p.est);
  return p;
}

TimeNs timeZero(const ReportInput& in) {
  if (in.t0) return *in.t0;
  return in.truth.empty() ? 0 : in.truth.front().t;
}

double relativeSeconds(const ReportInput& in, TimeNs t) { return nsToSeconds(t - timeZero(in)); }

bool inOutage(const std::vector<OutageInterval>& outages, TimeNs t) {
  return std::any_of(outages.begin(), outages.end(),
                     [t](const OutageInterval& o) { return t >= o.start && t <= o.start + o.duration; });
}

/// Writes `text` to `dir/name` whole or not at all.
void writeText(const std::string& dir, const std::string& name, const std::string& text) {
  writeTextFileAtomically(dir + "/" + name, text);
}

std::string trajectoryCsv(const ReportInput& in, const AssociatedPoses& p) {
  std::string s = trajectoryCsvHeader();
  for (std::size_t i = 0; i < p.truth.size(); ++i) s += trajectoryCsvRow(timeZero(in), in.options.outages, p.truth[i], p.aligned[i]);
  return s;
}

std::string nodesCsv(const ReportInput& in) {
  std::string s = nodesCsvHeader();
  for (const ReportNode& n : in.nodes) s += nodesCsvRow(timeZero(in), in.result.transform, n);
  return s;
}

std::string gnssCsv(const ReportInput& in) {
  std::string s = gnssCsvHeader();
  for (const ReportGnssEpoch& g : in.gnss) s += gnssCsvRow(timeZero(in), g);
  return s;
}

std::string framesCsv(const ReportInput& in) {
  std::string s = "sow,t_s,type,features,landmarks,new_landmarks,rejected_triangulation\n";
  for (const ReportFrame& f : in.frames) {
    s += csvTime(toWeekSow(f.t).sow);
    s += ',';
    s += csvTime(relativeSeconds(in, f.t));
    s += ',';
    s += frameTypeLetter(f.type);
    s += ',';
    s += std::to_string(f.features);
    s += ',';
    s += std::to_string(f.landmarks);
    s += ',';
    s += std::to_string(f.new_landmarks);
    s += ',';
    s += std::to_string(f.rejected_triangulation);
    s += '\n';
  }
  return s;
}

std::string reportJson(const ReportInput& in, const std::vector<ReportFigure>& figures) {
  // Appended piece by piece: `"literal" + std::string` chains trip g++ 12's -Wrestrict.
  std::string s = "{\"title\":";
  s += jsonString(in.title);
  s += ",\"facts\":[";
  for (std::size_t i = 0; i < in.facts.size(); ++i) {
    if (i) s += ',';
    s += '[';
    s += jsonString(in.facts[i].first);
    s += ',';
    s += jsonString(in.facts[i].second);
    s += ']';
  }
  s += "],\"t0_sow\":";
  s += jsonNumber(toWeekSow(timeZero(in)).sow);
  s += ",\"alignment\":";
  s += jsonString(alignmentModeName(in.options.alignment));
  s += ",\"sigma\":";
  s += reportTables(in).covariance ? "true" : "false";
  s += ",\"outages\":[";
  for (std::size_t i = 0; i < in.options.outages.size(); ++i) {
    const OutageInterval& o = in.options.outages[i];
    if (i) s += ',';
    s += "{\"start_s\":";
    s += jsonNumber(relativeSeconds(in, o.start));
    s += ",\"duration_s\":";
    s += jsonNumber(nsToSeconds(o.duration));
    s += '}';
  }
  s += "],\"files\":{\"trajectory\":\"trajectory.csv\",\"nodes\":";
  const ReportTables tables = reportTables(in);
  s += tables.nodes ? "\"nodes.csv\"" : "null";
  s += ",\"gnss\":";
  s += tables.gnss ? "\"gnss.csv\"" : "null";
  s += ",\"frames\":";
  s += tables.frames ? "\"frames.csv\"" : "null";
  s += "},\"figures\":[";
  for (std::size_t i = 0; i < figures.size(); ++i) {
    if (i) s += ',';
    s += "{\"file\":";
    s += jsonString(figures[i].file);
    s += ",\"caption\":";
    s += jsonString(figures[i].caption);
    s += '}';
  }
  s += "],\"checks\":[";
  for (std::size_t i = 0; i < in.checks.size(); ++i) {
    const ReportCheck& c = in.checks[i];
    if (i) s += ',';
    s += "{\"name\":";
    s += jsonString(c.name);
    s += ",\"measured\":";
    s += jsonNumber(c.measured);
    s += ",\"bound\":";
    s += jsonNumber(c.bound);
    s += ",\"ok\":";
    s += c.ok() ? "true" : "false";
    s += '}';
  }
  std::string metrics = formatEvalJson(in.result);
  while (!metrics.empty() && (metrics.back() == '\n' || metrics.back() == ' ')) metrics.pop_back();
  s += "],\"metrics\":";
  s += metrics;
  s += "}\n";
  return s;
}

void statsRow(std::string& s, const std::string& name, const ErrorStatistics& st) {
  s += "| " + name + " | " + std::to_string(st.n) + " | " + fixed("%.4f", st.rmse) + " | " + fixed("%.4f", st.mean) +
       " | " + fixed("%.4f", st.median) + " | " + fixed("%.4f", st.min) + " | " + fixed("%.4f", st.max) + " |\n";
}

std::string reportMarkdown(const ReportInput& in, const std::vector<ReportFigure>& figures,
                           const std::optional<std::string>& figures_note) {
  const EvalResult& r = in.result;
  std::string s = "# " + in.title + "\n\n";
  for (const auto& [what, value] : in.facts) s += "- **" + what + "**: " + value + "\n";
  s += "\n";
  if (!in.checks.empty()) {
    bool all = true;
    for (const ReportCheck& c : in.checks) all = all && c.ok();
    s += std::string("## Accuracy bounds: ") + (all ? "all hold" : "MISSED") + "\n\n";
    s += "| bound | measured | limit | |\n|---|---:|---:|---|\n";
    for (const ReportCheck& c : in.checks)
      s += "| " + mdCell(c.name) + " | " + fixed("%.4f", c.measured) + " | " + fixed("%.4f", c.bound) + " | " +
           (c.ok() ? "ok" : "**MISSED**") + " |\n";
    s += "\n";
  }
  s += std::string("## Accuracy (") + std::to_string(r.n_matched) + " poses; alignment " +
       alignmentModeName(r.alignment) + ")\n\n";
  s += "| error | n | RMSE | mean | median | min | max |\n|---|---:|---:|---:|---:|---:|---:|\n";
  statsRow(s, "ATE position (m)", r.ate_m);
  statsRow(s, "ARE attitude (deg)", r.are_deg);
  statsRow(s, "roll (deg)", r.attitude.roll);
  statsRow(s, "pitch (deg)", r.attitude.pitch);
  statsRow(s, "yaw (deg)", r.attitude.yaw);
  statsRow(s, "horizontal, unaligned (m)", r.position_unaligned.horizontal);
  statsRow(s, "vertical, unaligned (m)", r.position_unaligned.vertical);
  s += "\nRoll, pitch, yaw: ZYX angles of R_truth⁻¹ R_est, signed (their RMSE is the RMS, min and max are signed). "
       "Definitions: doc/evaluation.md.\n\n";
  bool any_relative = false;
  // rte_percent.n counts the pairs (an evaluation made as the run went keeps no pair list: streamed_evaluation.h).
  for (const RelativeErrorAtDistance& d : r.relative) any_relative = any_relative || d.rte_percent.n != 0;
  if (any_relative) {
    s += "## Relative errors over travelled distance\n\n";
    s += "| distance (m) | pairs | RTE mean (%) | RTE median (%) | RRE mean (deg) | RRE median (deg) |\n"
         "|---:|---:|---:|---:|---:|---:|\n";
    for (const RelativeErrorAtDistance& d : r.relative) {
      if (d.rte_percent.n == 0) continue;
      s += "| " + fixed("%g", d.distance_m) + " | " + std::to_string(d.rte_percent.n) + " | " +
           fixed("%.4f", d.rte_percent.mean) + " | " + fixed("%.4f", d.rte_percent.median) + " | " +
           fixed("%.4f", d.rre_deg.mean) + " | " + fixed("%.4f", d.rre_deg.median) + " |\n";
    }
    s += "\n";
  }
  if (!r.outages.outages.empty()) {
    s += "## GNSS outages (horizontal drift, unaligned)\n\n";
    s += "| start (s) | length (s) | max error (m) | at (s) | error at the end (m) |\n|---:|---:|---:|---:|---:|\n";
    for (const OutageDrift& d : r.outages.outages)
      s += "| " + fixed("%.1f", relativeSeconds(in, d.interval.start)) + " | " +
           fixed("%.1f", nsToSeconds(d.interval.duration)) + " | " + fixed("%.3f", d.max_horizontal_m) + " | " +
           fixed("%.1f", relativeSeconds(in, d.t_max)) + " | " + fixed("%.3f", d.final_horizontal_m) + " |\n";
    s += "\nRMS of the maxima: " + fixed("%.3f", r.outages.rms_max_horizontal_m) + " m.\n\n";
  }
  s += "## Figures\n\n";
  if (figures_note) {
    s += *figures_note + "\n\n";
  } else {
    s += "Times in s since " + fixed("SOW %.3f", toWeekSow(timeZero(in)).sow) +
         "; positions in the w frame (x north, y east, z down, m).\n\n";
    for (const ReportFigure& f : figures) s += "![" + f.caption + "](" + f.file + ")\n\n" + f.caption + "\n\n";
  }
  s += "## Data\n\n";
  s += "`report.json` (these metrics as `gvins eval --json` writes them, plus the figure list), `trajectory.csv` "
       "(every associated pose: truth, estimate, errors)";
  const ReportTables tables = reportTables(in);
  if (tables.nodes) s += ", `nodes.csv` (estimator nodes: errors, σ, NEES)";
  if (tables.gnss) s += ", `gnss.csv` (fix state per epoch)";
  if (tables.frames) s += ", `frames.csv` (features and landmarks per camera frame)";
  s += ". Columns: doc/reports.md.\n";
  return s;
}

}  // namespace

std::vector<ReportFigure> reportFigures(const ReportInput& in) {
  const ReportTables tables = reportTables(in);
  const bool sigma = tables.covariance;
  std::vector<ReportFigure> f;
  f.push_back({"top_view.png", "Top view: estimate and truth, start marked" +
                                   std::string(in.options.outages.empty() ? "" : ", GNSS outages coloured") + "."});
  f.push_back({"position_error.png", std::string("Position error (estimate − truth) north, east, down") +
                                         (sigma ? " with the estimator's ±3σ" : "") + "."});
  f.push_back({"attitude_error.png",
               std::string("Attitude error roll, pitch, yaw") + (sigma ? " with the estimator's ±3σ" : "") + "."});
  if (sigma)
    f.push_back({"nees.png", "NEES of position and attitude at the estimator nodes against the χ²(3) 95 % bounds."});
  if (tables.gnss) f.push_back({"gnss_fix.png", "GNSS fix state per epoch."});
  if (tables.frames)
    f.push_back({"camera_tracking.png",
                 "Landmarks in the latest keyframe (the paper's Fig. 11) and features tracked per frame."});
  return f;
}

std::string trajectoryCsvHeader() {
  return "sow,t_s,truth_x_m,truth_y_m,truth_z_m,est_x_m,est_y_m,est_z_m,err_x_m,err_y_m,err_z_m,err_horizontal_m,"
         "err_3d_m,truth_roll_deg,truth_pitch_deg,truth_yaw_deg,est_roll_deg,est_pitch_deg,est_yaw_deg,err_roll_deg,"
         "err_pitch_deg,err_yaw_deg,err_angle_deg,in_outage\n";
}

std::string trajectoryCsvRow(TimeNs t0, const std::vector<OutageInterval>& outages, const StampedPose& g,
                             const StampedPose& e) {
  // The per-pose errors of the metrics library, so the plots show exactly what the statistics summarize.
  const Eigen::Vector3d d = e.p - g.p;
  const Eigen::Vector3d rpy_g = eulerFromRotation(g.q.toRotationMatrix()) * kRadToDeg;
  const Eigen::Vector3d rpy_e = eulerFromRotation(e.q.toRotationMatrix()) * kRadToDeg;
  const Eigen::Vector3d axis = attitudeAxisError(g, e);
  std::string s = csvTime(toWeekSow(g.t).sow);
  s += ',';
  s += csvTime(nsToSeconds(g.t - t0));
  for (const Eigen::Vector3d* v : {&g.p, &e.p, &d})
    for (int k = 0; k < 3; ++k) cell(s, (*v)[k]);
  cell(s, std::hypot(d.x(), d.y()));
  cell(s, translationError(g, e));
  for (const Eigen::Vector3d* v : {&rpy_g, &rpy_e})
    for (int k = 0; k < 3; ++k) cell(s, (*v)[k]);
  cell(s, axis.x());
  cell(s, axis.y());
  cell(s, axis.z());
  cell(s, rotationErrorDeg(g, e));
  s += inOutage(outages, g.t) ? ",1\n" : ",0\n";
  return s;
}

std::string nodesCsvHeader() {
  return "sow,t_s,err_x_m,err_y_m,err_z_m,err_roll_deg,err_pitch_deg,err_yaw_deg,sigma_x_m,sigma_y_m,sigma_z_m,"
         "sigma_roll_deg,sigma_pitch_deg,sigma_yaw_deg,nees_position,nees_attitude\n";
}

std::string nodesCsvRow(TimeNs t0, const Sim3Transform& T, const ReportNode& n) {
  // Errors and σ are aligned like the poses (p' = R s p + t, R' = R R_est): the position covariance turns with R,
  // the body-frame attitude covariance does not change. The NEES is not: the covariance is the estimator's, of its
  // own unaligned state, and an alignment fitted to the whole run (posyaw in mode vins) takes out errors the
  // covariance rightly holds (the absolute position and yaw vins cannot observe). So it is computed on the
  // unaligned node, as gvins montecarlo's ANEES (tools/gins_scenario.cpp scoreOptimization) does.
  const StampedPose est = T.apply(n.est);
  const Eigen::Vector3d d = est.p - n.truth.p;
  const Eigen::Vector3d axis = attitudeAxisError(n.truth, est);
  std::string s = csvTime(toWeekSow(n.t).sow);
  s += ',';
  s += csvTime(nsToSeconds(n.t - t0));
  for (int k = 0; k < 3; ++k) cell(s, d[k]);
  cell(s, axis.x());
  cell(s, axis.y());
  cell(s, axis.z());
  Eigen::Vector3d sigma_p = Eigen::Vector3d::Constant(std::nan("")), sigma_a = sigma_p;
  PoseNees nees{std::nan(""), std::nan(""), std::nan("")};
  if (n.covariance) {
    Eigen::Matrix<double, 6, 6> C = *n.covariance;
    const Eigen::Matrix3d R = T.R * T.scale;
    C.topLeftCorner<3, 3>() = R * C.topLeftCorner<3, 3>() * R.transpose();
    C.topRightCorner<3, 3>() = R * C.topRightCorner<3, 3>();
    C.bottomLeftCorner<3, 3>() = C.topRightCorner<3, 3>().transpose();
    sigma_p = C.diagonal().head<3>().cwiseSqrt();
    sigma_a = C.diagonal().tail<3>().cwiseSqrt() * kRadToDeg;
    nees = poseNees(n.est, n.truth, *n.covariance);
  }
  for (int k = 0; k < 3; ++k) cell(s, sigma_p[k]);
  for (int k = 0; k < 3; ++k) cell(s, sigma_a[k]);
  cell(s, nees.position);
  cell(s, nees.attitude);
  s += '\n';
  return s;
}

std::string gnssCsvHeader() { return "sow,t_s,state,state_name\n"; }

std::string gnssCsvRow(TimeNs t0, const ReportGnssEpoch& g) {
  std::string s = csvTime(toWeekSow(g.t).sow);
  s += ',';
  s += csvTime(nsToSeconds(g.t - t0));
  s += ',';
  s += std::to_string(static_cast<int>(g.state));
  s += ',';
  s += fixStateName(g.state);
  s += '\n';
  return s;
}

ReportTables reportTables(const ReportInput& in) {
  if (in.streamed_tables) return *in.streamed_tables;
  ReportTables t;
  t.nodes = !in.nodes.empty();
  t.covariance =
      std::any_of(in.nodes.begin(), in.nodes.end(), [](const ReportNode& n) { return n.covariance.has_value(); });
  t.gnss = !in.gnss.empty();
  t.frames = !in.frames.empty();
  return t;
}

void clearReport(const std::string& dir) {
  clearOutputFiles(dir, {"report.html", "report.md", "report.json", "trajectory.csv", "nodes.csv", "gnss.csv",
                         "frames.csv", "top_view.png", "position_error.png", "attitude_error.png", "nees.png",
                         "gnss_fix.png", "camera_tracking.png", "figures.log"});
}

void writeReportMarkdown(const std::string& dir, const ReportInput& in,
                         const std::optional<std::string>& figures_note) {
  writeText(dir, "report.md", reportMarkdown(in, reportFigures(in), figures_note));
}

void writeReportSummary(const std::string& dir, const ReportInput& in,
                        const std::optional<std::string>& figures_note) {
  GVINS_ASSERT(in.streamed_tables.has_value(), "writeReportSummary completes a report whose tables were streamed");
  const std::vector<ReportFigure> figures = reportFigures(in);
  writeText(dir, "report.json", reportJson(in, figures));
  writeText(dir, "report.md", reportMarkdown(in, figures, figures_note));
}

void writeReportData(const std::string& dir, const ReportInput& in, const std::optional<std::string>& figures_note) {
  GVINS_ASSERT(!in.streamed_tables.has_value(), "the tables of this report were written as the run went");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "", "cannot create the report folder: " + ec.message());
  const AssociatedPoses poses = associatedPoses(in);
  const std::vector<ReportFigure> figures = reportFigures(in);
  // A reused folder keeps no figure or table of an earlier report that this one does not write.
  clearReport(dir);
  writeText(dir, "trajectory.csv", trajectoryCsv(in, poses));
  if (!in.nodes.empty()) writeText(dir, "nodes.csv", nodesCsv(in));
  if (!in.gnss.empty()) writeText(dir, "gnss.csv", gnssCsv(in));
  if (!in.frames.empty()) writeText(dir, "frames.csv", framesCsv(in));
  writeText(dir, "report.json", reportJson(in, figures));
  writeText(dir, "report.md", reportMarkdown(in, figures, figures_note));
}

}  // namespace gvins::tools
