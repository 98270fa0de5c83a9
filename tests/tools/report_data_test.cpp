// writeReportData: the columns and values of the report's CSVs and report.json for a small hand-made trajectory pair
// whose errors are known exactly (a constant offset and a constant 10° yaw error), and what a reused folder keeps.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gvins/common/rotation.h"
#include "gvins/tools/report_data.h"
#include "../common/file_contents.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

/// A CSV as header name -> column of cells (text), checking that every row has as many cells as the header.
std::map<std::string, std::vector<std::string>> readCsv(const fs::path& path, std::vector<std::string>* header_out) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  std::map<std::string, std::vector<std::string>> cols;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    EXPECT_EQ(cells.size(), header.size()) << path << ": " << line;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) cols[header[k]].push_back(cells[k]);
  }
  if (header_out) *header_out = header;
  return cols;
}

/// A value printed with 9 significant digits reads back within half a unit of its last digit.
void expectPrinted(const std::string& cell, double value) {
  EXPECT_NEAR(std::stod(cell), value, 5e-9 * std::max(1.0, std::abs(value))) << cell;
}

std::vector<double> numbers(const std::vector<std::string>& cells) {
  std::vector<double> v;
  for (const std::string& c : cells) v.push_back(std::stod(c));
  return v;
}

constexpr double kT0Sow = 1000.0;
const double kYawErrorDeg = 10.0;

TimeNs at(double s) { return fromWeekSow(0, kT0Sow + s); }

Eigen::Quaterniond yawBy(double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kDegToRad, Eigen::Vector3d::UnitZ()));
}

/// Truth along x at 1 m/s; the estimate 0.5 m north, 0.25 m east and 1 m up (down −1) of it, turned 10° in yaw.
/// One GNSS outage from 1 s to 3 s.
ReportInput handMadeReport() {
  ReportInput in;
  in.title = "hand-made | report";
  in.facts = {{"what", "a \"quoted\" fact"}};
  for (int k = 0; k < 5; ++k) {
    in.truth.push_back({at(k), Eigen::Vector3d(k, 0.0, 0.0), Eigen::Quaterniond::Identity()});
    in.est.push_back({at(k), Eigen::Vector3d(k + 0.5, 0.25, -1.0), yawBy(kYawErrorDeg)});
  }
  in.options.outages = {{at(1.0), secondsToNs(2.0)}};
  in.result = evaluateTrajectories(in.truth, in.est, in.options);
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
  const double d = kDegToRad;
  cov.diagonal() << 0.01, 0.04, 0.09, d * d, 4 * d * d, 9 * d * d;  // σ 0.1, 0.2, 0.3 m and 1, 2, 3 deg
  in.nodes.push_back({at(2.0), in.est[2], in.truth[2], cov});
  in.nodes.push_back({at(3.0), in.est[3], in.truth[3], std::nullopt});
  in.gnss = {{at(0), GnssFixState::kFixed},
             {at(1), GnssFixState::kNone},
             {at(2), GnssFixState::kNone},
             {at(3), GnssFixState::kFloat},
             {at(4), GnssFixState::kSingle}};
  in.frames = {{at(0.5), FrameType::kKeyframe, 120, 40, 6, 3},
               {at(0.6), FrameType::kNone, 118, 39},
               {at(0.7), FrameType::kObservation, 110, 35}};
  in.checks = {{"ATE position RMSE (m)", in.result.ate_m.rmse, 2.0}, {"ARE RMSE (deg)", in.result.are_deg.rmse, 5.0}};
  return in;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "gvins_report_data_test" / name;
  fs::remove_all(dir);
  return dir;
}

TEST(ReportData, TrajectoryCsvHoldsTheExactErrorsOfEveryAssociatedPose) {
  const fs::path dir = freshDir("trajectory");
  writeReportData(dir.string(), handMadeReport());
  std::vector<std::string> header;
  const auto c = readCsv(dir / "trajectory.csv", &header);
  const std::vector<std::string> expected_header = {"sow",
                                                    "t_s",
                                                    "truth_x_m",
                                                    "truth_y_m",
                                                    "truth_z_m",
                                                    "est_x_m",
                                                    "est_y_m",
                                                    "est_z_m",
                                                    "err_x_m",
                                                    "err_y_m",
                                                    "err_z_m",
                                                    "err_horizontal_m",
                                                    "err_3d_m",
                                                    "truth_roll_deg",
                                                    "truth_pitch_deg",
                                                    "truth_yaw_deg",
                                                    "est_roll_deg",
                                                    "est_pitch_deg",
                                                    "est_yaw_deg",
                                                    "err_roll_deg",
                                                    "err_pitch_deg",
                                                    "err_yaw_deg",
                                                    "err_angle_deg",
                                                    "in_outage"};
  EXPECT_EQ(header, expected_header);
  ASSERT_EQ(c.at("sow").size(), 5u);
  EXPECT_EQ(c.at("sow")[0], "1000.000000");
  EXPECT_EQ(c.at("t_s")[4], "4.000000");
  EXPECT_EQ(numbers(c.at("t_s")), (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(numbers(c.at("truth_x_m")), (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(numbers(c.at("est_x_m")), (std::vector<double>{0.5, 1.5, 2.5, 3.5, 4.5}));
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(std::stod(c.at("err_x_m")[k]), 0.5);
    EXPECT_EQ(std::stod(c.at("err_y_m")[k]), 0.25);
    EXPECT_EQ(std::stod(c.at("err_z_m")[k]), -1.0);
    // Printed to 9 significant digits.
    expectPrinted(c.at("err_horizontal_m")[k], std::hypot(0.5, 0.25));
    expectPrinted(c.at("err_3d_m")[k], std::sqrt(0.25 + 0.0625 + 1.0));
    EXPECT_NEAR(std::stod(c.at("truth_yaw_deg")[k]), 0.0, 1e-12);
    EXPECT_NEAR(std::stod(c.at("est_yaw_deg")[k]), kYawErrorDeg, 1e-8);
    EXPECT_NEAR(std::stod(c.at("err_yaw_deg")[k]), kYawErrorDeg, 1e-8);
    EXPECT_NEAR(std::stod(c.at("err_roll_deg")[k]), 0.0, 1e-12);
    EXPECT_NEAR(std::stod(c.at("err_pitch_deg")[k]), 0.0, 1e-12);
    EXPECT_NEAR(std::stod(c.at("err_angle_deg")[k]), kYawErrorDeg, 1e-8);
  }
  // The outage [1 s, 3 s] holds its ends.
  EXPECT_EQ(c.at("in_outage"), (std::vector<std::string>{"0", "1", "1", "1", "0"}));
}

TEST(ReportData, NodesCsvHoldsSigmaAndNeesWhereACovarianceWasComputed) {
  const fs::path dir = freshDir("nodes");
  writeReportData(dir.string(), handMadeReport());
  const auto c = readCsv(dir / "nodes.csv", nullptr);
  ASSERT_EQ(c.at("t_s").size(), 2u);
  EXPECT_EQ(numbers(c.at("t_s")), (std::vector<double>{2, 3}));
  EXPECT_EQ(std::stod(c.at("err_x_m")[0]), 0.5);
  EXPECT_EQ(std::stod(c.at("err_z_m")[1]), -1.0);
  EXPECT_NEAR(std::stod(c.at("err_yaw_deg")[0]), kYawErrorDeg, 1e-8);
  EXPECT_NEAR(std::stod(c.at("sigma_x_m")[0]), 0.1, 1e-12);
  EXPECT_NEAR(std::stod(c.at("sigma_y_m")[0]), 0.2, 1e-12);
  EXPECT_NEAR(std::stod(c.at("sigma_z_m")[0]), 0.3, 1e-12);
  EXPECT_NEAR(std::stod(c.at("sigma_roll_deg")[0]), 1.0, 1e-9);
  EXPECT_NEAR(std::stod(c.at("sigma_pitch_deg")[0]), 2.0, 1e-9);
  EXPECT_NEAR(std::stod(c.at("sigma_yaw_deg")[0]), 3.0, 1e-9);
  // NEES = Σ e²/σ²: position 0.5²/0.01 + 0.25²/0.04 + 1²/0.09; attitude (10°/3°)² (a pure yaw error).
  expectPrinted(c.at("nees_position")[0], 25.0 + 1.5625 + 1.0 / 0.09);
  expectPrinted(c.at("nees_attitude")[0], (10.0 / 3.0) * (10.0 / 3.0));
  // The second node has no covariance: its σ and NEES are absent, not zero.
  for (const char* col : {"sigma_x_m", "sigma_yaw_deg", "nees_position", "nees_attitude"})
    EXPECT_EQ(c.at(col)[1], "nan") << col;
}

// The NEES column is the unaligned one (the estimator's covariance is of its own state, as in gvins montecarlo),
// while the error columns follow the report's alignment: with an alignment that takes out the whole position
// error, the errors are zero and the NEES is what it was.
TEST(ReportData, NodesCsvNeesIsTheUnalignedOneWhateverTheAlignment) {
  ReportInput in = handMadeReport();
  in.options.alignment = AlignmentMode::kPosYaw;  // as mode vins; the estimate is the truth shifted: all taken out
  in.result = evaluateTrajectories(in.truth, in.est, in.options);
  const fs::path dir = freshDir("nodes_aligned");
  writeReportData(dir.string(), in);
  const auto c = readCsv(dir / "nodes.csv", nullptr);
  ASSERT_EQ(c.at("t_s").size(), 2u);
  EXPECT_LT(std::abs(std::stod(c.at("err_x_m")[0])), 1e-9);  // aligned away
  expectPrinted(c.at("nees_position")[0], 25.0 + 1.5625 + 1.0 / 0.09);
}

TEST(ReportData, GnssAndFramesCsvListEveryEpochAndFrame) {
  const fs::path dir = freshDir("gnss_frames");
  writeReportData(dir.string(), handMadeReport());
  const auto g = readCsv(dir / "gnss.csv", nullptr);
  EXPECT_EQ(g.at("state"), (std::vector<std::string>{"3", "0", "0", "2", "1"}));
  EXPECT_EQ(g.at("state_name"), (std::vector<std::string>{"fixed", "none", "none", "float", "single"}));
  EXPECT_EQ(numbers(g.at("t_s")), (std::vector<double>{0, 1, 2, 3, 4}));
  const auto f = readCsv(dir / "frames.csv", nullptr);
  EXPECT_EQ(f.at("type"), (std::vector<std::string>{"K", "T", "O"}));
  EXPECT_EQ(f.at("features"), (std::vector<std::string>{"120", "118", "110"}));
  EXPECT_EQ(f.at("landmarks"), (std::vector<std::string>{"40", "39", "35"}));
  EXPECT_EQ(f.at("new_landmarks"), (std::vector<std::string>{"6", "0", "0"}));
  EXPECT_EQ(f.at("rejected_triangulation"), (std::vector<std::string>{"3", "0", "0"}));
  EXPECT_EQ(f.at("t_s"), (std::vector<std::string>{"0.500000", "0.600000", "0.700000"}));
}

TEST(ReportData, ReportJsonHoldsTheMetricsBitForBitAndTheFigureList) {
  const fs::path dir = freshDir("json");
  const ReportInput in = handMadeReport();
  writeReportData(dir.string(), in);
  const YAML::Node j = YAML::LoadFile((dir / "report.json").string());  // JSON is YAML
  EXPECT_EQ(j["title"].as<std::string>(), "hand-made | report");
  EXPECT_EQ(j["facts"][0][1].as<std::string>(), "a \"quoted\" fact");
  EXPECT_EQ(j["t0_sow"].as<double>(), kT0Sow);
  EXPECT_EQ(j["alignment"].as<std::string>(), "none");
  EXPECT_TRUE(j["sigma"].as<bool>());
  ASSERT_EQ(j["outages"].size(), 1u);
  EXPECT_EQ(j["outages"][0]["start_s"].as<double>(), 1.0);
  EXPECT_EQ(j["outages"][0]["duration_s"].as<double>(), 2.0);
  EXPECT_EQ(j["files"]["nodes"].as<std::string>(), "nodes.csv");
  EXPECT_EQ(j["files"]["frames"].as<std::string>(), "frames.csv");
  std::vector<std::string> figures;
  for (const YAML::Node& f : j["figures"]) figures.push_back(f["file"].as<std::string>());
  EXPECT_EQ(figures, (std::vector<std::string>{"top_view.png", "position_error.png", "attitude_error.png", "nees.png",
                                               "gnss_fix.png", "camera_tracking.png"}));
  EXPECT_EQ(j["checks"][0]["name"].as<std::string>(), "ATE position RMSE (m)");
  EXPECT_TRUE(j["checks"][0]["ok"].as<bool>());
  EXPECT_FALSE(j["checks"][1]["ok"].as<bool>());
  EXPECT_EQ(j["checks"][1]["bound"].as<double>(), 5.0);
  // The metrics are gvins eval --json's, to the bit.
  EXPECT_EQ(j["metrics"]["ate_m"]["rmse"].as<double>(), in.result.ate_m.rmse);
  EXPECT_EQ(j["metrics"]["ate_m"]["rmse"].as<double>(), std::sqrt(0.25 + 0.0625 + 1.0));
  EXPECT_EQ(j["metrics"]["are_deg"]["max"].as<double>(), in.result.are_deg.max);
  EXPECT_EQ(j["metrics"]["n_matched"].as<int>(), 5);
  EXPECT_EQ(j["metrics"]["outages"]["intervals"][0]["n"].as<int>(), 3);
}

TEST(ReportData, ReportMarkdownShowsBoundsMetricsAndFigures) {
  const fs::path dir = freshDir("markdown");
  writeReportData(dir.string(), handMadeReport());
  const std::string md = test::fileBytes(dir / "report.md");
  EXPECT_EQ(md.rfind("# hand-made | report\n", 0), 0u);
  // ATE 1.15 m is within 2 m; ARE 10° is not within 5°.
  EXPECT_NE(md.find("## Accuracy bounds: MISSED"), std::string::npos) << md;
  EXPECT_NE(md.find("| ATE position RMSE (m) | 1.1456 | 2.0000 | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ARE RMSE (deg) | 10.0000 | 5.0000 | **MISSED** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ATE position (m) | 5 | 1.1456 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.0 | 2.0 |"), std::string::npos) << "outage row\n" << md;
  for (const char* png :
       {"top_view.png", "position_error.png", "attitude_error.png", "nees.png", "gnss_fix.png", "camera_tracking.png"})
    EXPECT_NE(md.find(std::string("](") + png + ")"), std::string::npos) << png;

  // Figures that could not be drawn: a note instead of broken image links; the data stays.
  writeReportMarkdown(dir.string(), handMadeReport(), "The figures were not drawn: no python3.");
  const std::string note = test::fileBytes(dir / "report.md");
  EXPECT_EQ(note.find("!["), std::string::npos);
  EXPECT_NE(note.find("The figures were not drawn: no python3."), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "trajectory.csv"));
}

TEST(ReportData, WithoutNodesGnssOrCameraOnlyTheTrajectoryFiguresAndNoStaleFiles) {
  const fs::path dir = freshDir("reused");
  writeReportData(dir.string(), handMadeReport());
  ASSERT_TRUE(fs::exists(dir / "nodes.csv"));
  std::ofstream(dir / "nees.png") << "a figure of the earlier report";
  ReportInput in = handMadeReport();
  in.nodes.clear();
  in.gnss.clear();
  in.frames.clear();
  writeReportData(dir.string(), in);
  for (const char* gone : {"nodes.csv", "gnss.csv", "frames.csv", "nees.png"})
    EXPECT_FALSE(fs::exists(dir / gone)) << gone << " of the earlier report is still there";
  const YAML::Node j = YAML::LoadFile((dir / "report.json").string());
  EXPECT_FALSE(j["sigma"].as<bool>());
  EXPECT_TRUE(j["files"]["nodes"].IsNull());
  EXPECT_EQ(j["figures"].size(), 3u);
  // Nodes without any covariance: no σ, no NEES figure.
  in.nodes.push_back({at(2.0), in.est[2], in.truth[2], std::nullopt});
  EXPECT_EQ(reportFigures(in).size(), 3u);
}

TEST(ReportData, TimeZeroIsTheGivenStart) {
  const fs::path dir = freshDir("t0");
  ReportInput in = handMadeReport();
  in.t0 = at(-10.0);  // e.g. the scenario start, before the estimator's first pose
  writeReportData(dir.string(), in);
  const auto c = readCsv(dir / "trajectory.csv", nullptr);
  EXPECT_EQ(numbers(c.at("t_s")), (std::vector<double>{10, 11, 12, 13, 14}));
  EXPECT_EQ(YAML::LoadFile((dir / "report.json").string())["outages"][0]["start_s"].as<double>(), 11.0);
}

}  // namespace
}  // namespace gvins::tools
