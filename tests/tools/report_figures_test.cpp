// The report scripts (tools/report/) on report data: every figure drawn, one self-contained report.html that embeds
// each of them byte for byte and loads nothing; what a missing interpreter or matplotlib gives; where the scripts are
// found; `gvins eval --report`.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <opencv2/imgcodecs.hpp>

#include "cli_capture.h"
#include "gvins/common/rotation.h"
#include "gvins/tools/report_data.h"
#include "gvins/tools/report_figures.h"
#include "../common/file_contents.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

/// RFC 4648 base64 (the data URIs of report.html).
std::string base64Decode(const std::string& text) {
  static const std::string kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  int bits = 0, value = 0;
  for (const char c : text) {
    if (c == '=') break;
    const std::size_t k = kAlphabet.find(c);
    if (k == std::string::npos) continue;
    value = (value << 6) | static_cast<int>(k);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((value >> bits) & 0xff);
    }
  }
  return out;
}

/// Every src="..." and href="..." of an HTML page, in order: (attribute, value).
std::vector<std::pair<std::string, std::string>> attributeValues(const std::string& html) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string attr : {"src", "href"}) {
    const std::string key = " " + attr + "=\"";
    for (std::size_t pos = html.find(key); pos != std::string::npos; pos = html.find(key, pos + 1)) {
      const std::size_t begin = pos + key.size();
      const std::size_t end = html.find('"', begin);
      if (end == std::string::npos) break;
      out.emplace_back(attr, html.substr(begin, end - begin));
    }
  }
  return out;
}

/// Sets an environment variable for the scope of one test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TimeNs at(double s) { return fromWeekSow(0, 2000.0 + s); }

/// A minute of a turning path with a slowly growing error, covariances, GNSS states, an outage and camera frames:
/// data for every figure of a run report.
ReportInput everyFigureReport() {
  ReportInput in;
  in.title = "report figures test";
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d p(20.0 * std::sin(0.05 * t), 20.0 * (1.0 - std::cos(0.05 * t)), 0.0);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.05 * t, Eigen::Vector3d::UnitZ()));
    in.truth.push_back({at(t), p, q});
    const Eigen::Vector3d e(0.02 * std::sin(0.3 * t), 0.01 * t / 60.0, -0.01);
    in.est.push_back({at(t), p + e, q * Eigen::Quaterniond(Eigen::AngleAxisd(0.002, Eigen::Vector3d::UnitX()))});
  }
  in.options.outages = {{at(30.0), secondsToNs(10.0)}};
  in.result = evaluateTrajectories(in.truth, in.est, in.options);
  for (int k = 1; k < 60; ++k) {
    Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
    cov.diagonal().tail<3>().setConstant(1e-6);
    in.nodes.push_back({at(k), in.est[10 * k], in.truth[10 * k], cov});
    in.gnss.push_back({at(k), k >= 30 && k <= 40 ? GnssFixState::kNone : GnssFixState::kFixed});
  }
  for (int k = 0; k < 300; ++k)
    in.frames.push_back({at(0.2 * k), k % 5 == 0 ? FrameType::kKeyframe : FrameType::kNone, 150 - k % 7, 60 + k % 11});
  return in;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "gvins_report_figures_test" / name;
  fs::remove_all(dir);
  return dir;
}

TEST(ReportFigures, EveryFigureDrawnAndEmbeddedInASelfContainedPage) {
  const fs::path dir = freshDir("all");
  const ReportInput in = everyFigureReport();
  writeReportData(dir.string(), in);
  const FiguresOutcome out = drawReportFigures(dir.string());
  ASSERT_TRUE(out.ok) << out.message << "\n" << test::fileBytes(dir / "figures.log");
  EXPECT_EQ(out.message, "report: " + dir.string() + "/report.html");

  const std::vector<ReportFigure> figures = reportFigures(in);
  ASSERT_EQ(figures.size(), 6u);
  for (const ReportFigure& f : figures) {
    const cv::Mat png = cv::imread((dir / f.file).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(png.empty()) << f.file << " is not a readable PNG";
    EXPECT_GE(png.cols, 800) << f.file;
    EXPECT_GE(png.rows, 250) << f.file;
    EXPECT_FALSE(fs::exists(dir / (f.file + ".partial.png")));
  }

  const std::string html = test::fileBytes(dir / "report.html");
  // Every image is a data URI whose bytes are the PNG's, in the figures' order. (Searched by hand: std::regex
  // recurses per character and overflows the stack on 100 kB of base64.)
  const std::vector<std::pair<std::string, std::string>> refs = attributeValues(html);
  std::vector<std::string> embedded;
  for (const auto& [attr, value] : refs) {
    // Nothing the page would load: no src or href other than a data URI.
    EXPECT_EQ(value.rfind("data:", 0), 0u) << "external reference " << attr << "=" << value.substr(0, 80);
    const std::string png_prefix = "data:image/png;base64,";
    if (attr == "src" && value.rfind(png_prefix, 0) == 0)
      embedded.push_back(base64Decode(value.substr(png_prefix.size())));
  }
  ASSERT_EQ(embedded.size(), figures.size());
  for (std::size_t k = 0; k < figures.size(); ++k)
    EXPECT_TRUE(embedded[k] == test::fileBytes(dir / figures[k].file)) << figures[k].file << " is not embedded as drawn";
  // No stylesheet, script or frame either.
  for (const char* tag : {"<link", "<script", "<iframe", "@import", "url("})
    EXPECT_EQ(html.find(tag), std::string::npos) << tag;
  EXPECT_NE(html.find("<title>report figures test</title>"), std::string::npos);
  EXPECT_NE(html.find("<table>"), std::string::npos) << "the markdown tables became HTML tables";
}

TEST(ReportFigures, MakeHtmlRefusesAMissingImage) {
  const fs::path dir = freshDir("missing_image");
  fs::create_directories(dir);
  std::ofstream(dir / "report.md") << "# t\n\n![a figure](absent.png)\n";
  const std::optional<std::string> tools = findReportTools("");
  ASSERT_TRUE(tools);
  const std::string cmd =
      reportPython() + " " + *tools + "/make_html.py " + dir.string() + " > " + (dir / "log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << test::fileBytes(dir / "log");
  EXPECT_NE(test::fileBytes(dir / "log").find("absent.png: no such file"), std::string::npos) << test::fileBytes(dir / "log");
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

TEST(ReportFigures, MissingInterpreterOrMatplotlibIsSaidInOneLine) {
  const fs::path dir = freshDir("no_python");
  writeReportData(dir.string(), everyFigureReport());
  {
    const ScopedEnv env("GVINS_PYTHON", "/nonexistent/python3");
    const FiguresOutcome out = drawReportFigures(dir.string());
    EXPECT_FALSE(out.ok);
    EXPECT_NE(out.message.find("/nonexistent/python3"), std::string::npos) << out.message;
    EXPECT_NE(out.message.find("python3-matplotlib"), std::string::npos) << out.message;
    EXPECT_EQ(out.message.find('\n'), std::string::npos);
  }
  {
    // Debian's python3 without its site packages (-S): as a machine without python3-matplotlib.
    const fs::path wrapper = dir / "python3_without_site";
    std::ofstream(wrapper) << "#!/bin/sh\nexec " << reportPython() << " -S \"$@\"\n";
    fs::permissions(wrapper, fs::perms::owner_all);
    const ScopedEnv env("GVINS_PYTHON", wrapper.string());
    const FiguresOutcome out = drawReportFigures(dir.string());
    EXPECT_FALSE(out.ok);
    EXPECT_NE(out.message.find("is not installed"), std::string::npos) << out.message;
    EXPECT_NE(out.message.find("python3-matplotlib"), std::string::npos) << out.message;
  }
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "report.json"));
}

TEST(ReportFigures, ScriptsFoundFromTheEnvironmentAnInstallLayoutOrTheSourceTree) {
  const fs::path root = freshDir("layout");
  const fs::path installed = root / "prefix" / "share" / "gvins" / "report";
  fs::create_directories(installed);
  std::ofstream(installed / kReportScript) << "# stand-in\n";
  const std::string exe = (root / "prefix" / "bin" / "gvins").string();
  EXPECT_EQ(findReportTools(exe), fs::weakly_canonical(installed).string());
  const fs::path custom = root / "custom";
  fs::create_directories(custom);
  std::ofstream(custom / kReportScript) << "# stand-in\n";
  {
    const ScopedEnv env("GVINS_REPORT_TOOLS", custom.string());
    EXPECT_EQ(findReportTools(exe), fs::weakly_canonical(custom).string());
  }
  // Neither: the source tree of this build.
  EXPECT_EQ(findReportTools((root / "elsewhere" / "gvins").string()),
            fs::weakly_canonical(fs::path(GVINS_SOURCE_DIR) / "tools" / "report").string());
}

const std::string kTruth = std::string(GVINS_TEST_DATA_DIR) + "/eval/truth.txt";
const std::string kEst = std::string(GVINS_TEST_DATA_DIR) + "/eval/estimate.txt";

TEST(ReportFigures, EvalWritesTheReportOfTwoTumFiles) {
  const fs::path dir = freshDir("eval");
  const test::CliResult r = test::runSubcommand(
      "eval", {"--truth", kTruth, "--est", kEst, "--outage", "357100:20", "--report", dir.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("report: " + dir.string() + "/report.html"), std::string::npos) << r.out;
  for (const char* f : {"report.html", "report.md", "report.json", "trajectory.csv", "top_view.png",
                        "position_error.png", "attitude_error.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "nodes.csv"));  // no estimator: no σ
  const YAML::Node j = YAML::LoadFile((dir / "report.json").string());
  EXPECT_EQ(j["outages"].size(), 1u);
  EXPECT_EQ(j["figures"].size(), 3u);

  // --json keeps stdout pure JSON: the report line goes to stderr.
  const test::CliResult js =
      test::runSubcommand("eval", {"--truth", kTruth, "--est", kEst, "--json", "--report", dir.string()});
  ASSERT_EQ(js.code, kExitOk);
  EXPECT_EQ(js.out.find("report:"), std::string::npos);
  EXPECT_NE(js.err.find("report: "), std::string::npos);
}

TEST(ReportFigures, EvalWithoutPythonStillWritesTheDataAndExitsZero) {
  const fs::path dir = freshDir("eval_no_python");
  const ScopedEnv env("GVINS_PYTHON", "/nonexistent/python3");
  const test::CliResult r = test::runSubcommand("eval", {"--truth", kTruth, "--est", kEst, "--report", dir.string()});
  EXPECT_EQ(r.code, kExitOk);
  EXPECT_NE(r.out.find("figures not drawn"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "report.json"));
  EXPECT_TRUE(fs::exists(dir / "trajectory.csv"));
  EXPECT_NE(test::fileBytes(dir / "report.md").find("The figures were not drawn"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

}  // namespace
}  // namespace gvins::tools
