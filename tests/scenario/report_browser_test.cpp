// The report of a short scenario as a person sees it: `gvins scenario ci_gins --out` writes report.html, headless
// Chromium renders it, and the screenshot must show the plots (the estimate's blue lines, the orange ±3σ bands), not
// only text, and a probe in the page must count every image as decoded by the browser. The same page with its images
// broken must fail both checks (so they can fail). Skipped only when chromium is not installed.
#include <unistd.h>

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

#include "gvins/tools/subcommands.h"
#include "../common/file_contents.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> findChromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(ss, dir, ':');) {
      const fs::path p = fs::path(dir) / name;
      if (access(p.c_str(), X_OK) == 0) return p.string();
    }
  }
  return std::nullopt;
}

/// Runs headless Chromium on `html` (its own profile folder, a time limit) with `mode` (--screenshot=... or
/// --dump-dom); returns the exit status, the output in `out_file`.
int runChromium(const std::string& chromium, const fs::path& html, const std::string& mode, const fs::path& work,
                const fs::path& out_file) {
  const std::string cmd = "timeout 120 " + chromium + " --headless --no-sandbox --disable-gpu --hide-scrollbars" +
                          " --user-data-dir=" + (work / "profile").string() + " " + mode +
                          " --window-size=1280,6000 file://" + fs::absolute(html).string() + " > " + out_file.string() +
                          " 2> " + (work / "chromium.log").string();
  return std::system(cmd.c_str());
}

/// What a screenshot shows: the share of non-white pixels, and the pixels in the colours only the plots use.
struct ScreenshotCounts {
  double non_white = 0.0;
  long estimate_blue = 0;  ///< the estimate / error lines (#1f77b4)
  long sigma_band = 0;     ///< the ±3σ bands (#ff7f0e at 28 % over white)
};

ScreenshotCounts countPixels(const fs::path& png) {
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);  // BGR
  ScreenshotCounts c;
  if (img.empty()) return c;
  long non_white = 0;
  for (int r = 0; r < img.rows; ++r) {
    for (int k = 0; k < img.cols; ++k) {
      const cv::Vec3b& p = img.at<cv::Vec3b>(r, k);
      const int b = p[0], g = p[1], red = p[2];
      if (b < 235 || g < 235 || red < 235) ++non_white;
      if (std::abs(red - 31) < 40 && std::abs(g - 119) < 40 && std::abs(b - 180) < 40) ++c.estimate_blue;
      if (red >= 245 && std::abs(g - 219) < 15 && std::abs(b - 188) < 15) ++c.sigma_band;
    }
  }
  c.non_white = static_cast<double>(non_white) / (static_cast<double>(img.rows) * img.cols);
  return c;
}

/// Plots drawn: a page of text and tables alone has no pixel of the plot colours and is mostly white.
bool plotsVisible(const ScreenshotCounts& c) {
  return c.non_white > 0.08 && c.estimate_blue > 2000 && c.sigma_band > 100000;
}

/// `html` with a script that, once the page has loaded, writes into the title how many images the browser decoded.
void writeProbe(const std::string& html, const fs::path& out) {
  const std::string probe =
      "<script>window.addEventListener('load',function(){var im=document.images,n=0;for(var k=0;k<im.length;k++)"
      "if(im[k].complete&&im[k].naturalWidth>0)n++;document.title='images-loaded '+n+' of '+im.length;});</script>";
  std::string page = html;
  const std::size_t end = page.rfind("</body>");
  page.insert(end == std::string::npos ? page.size() : end, probe);
  std::ofstream(out, std::ios::binary) << page;
}

/// `html` with the base64 payload of its images from the `first`-th (0-based) on replaced by bytes that are no image.
std::string breakImages(std::string html, std::size_t first) {
  const std::string key = ";base64,";
  std::size_t n = 0;
  for (std::size_t pos = html.find(key); pos != std::string::npos; pos = html.find(key, pos + 1), ++n) {
    if (n < first) continue;
    const std::size_t begin = pos + key.size();
    const std::size_t end = html.find('"', begin);
    html.replace(begin, end - begin, "AAAA");
  }
  return html;
}

std::string pageTitle(const fs::path& dom) {
  const std::string text = test::fileBytes(dom);
  const std::size_t a = text.find("<title>"), b = text.find("</title>");
  return a == std::string::npos || b == std::string::npos ? std::string() : text.substr(a + 7, b - a - 7);
}

TEST(ReportBrowser, ScenarioReportShowsItsPlotsInChromium) {
  const std::optional<std::string> chromium = findChromium();
  if (!chromium)
    GTEST_SKIP() << "chromium is not installed (Debian package chromium, tools/setup_debian.sh): the report is not "
                    "checked in a browser";
  const fs::path work = fs::temp_directory_path() / "gvins_report_browser_test";
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string scenario = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml";
  ASSERT_EQ(runGvins({"scenario", scenario, "--out", (work / "run").string()}), kExitOk);
  const fs::path report = work / "run" / "report";
  const fs::path html = report / "report.html";
  ASSERT_TRUE(fs::exists(html)) << test::fileBytes(report / "figures.log");
  const std::size_t figures = YAML::LoadFile((report / "report.json").string())["figures"].size();
  ASSERT_GE(figures, 5u);  // top view, position, attitude, NEES, GNSS fix state

  // One Chromium run per page gives both the screenshot and the DOM after loading (the probe's count of decoded
  // images in the title). The report shows its plots, and the browser decoded every image.
  writeProbe(test::fileBytes(html), report / "probe.html");
  ASSERT_EQ(runChromium(*chromium, report / "probe.html",
                        "--screenshot=" + (work / "report.png").string() + " --dump-dom", work, work / "dom.html"),
            0)
      << test::fileBytes(work / "chromium.log");
  const ScreenshotCounts good = countPixels(work / "report.png");
  EXPECT_TRUE(plotsVisible(good)) << "non-white " << good.non_white << ", estimate-blue pixels " << good.estimate_blue
                                  << ", σ-band pixels " << good.sigma_band;
  EXPECT_EQ(pageTitle(work / "dom.html"),
            "images-loaded " + std::to_string(figures) + " of " + std::to_string(figures));

  // The same page with its images broken fails both checks: they see the pictures, not the text around them.
  writeProbe(breakImages(test::fileBytes(html), 0), report / "probe_broken.html");
  ASSERT_EQ(
      runChromium(*chromium, report / "probe_broken.html",
                  "--screenshot=" + (work / "broken.png").string() + " --dump-dom", work, work / "dom_broken.html"),
      0);
  const ScreenshotCounts bad = countPixels(work / "broken.png");
  EXPECT_FALSE(plotsVisible(bad)) << "non-white " << bad.non_white << ", estimate-blue pixels " << bad.estimate_blue;
  EXPECT_GT(bad.non_white, 0.0) << "the broken page still shows its text";
  EXPECT_EQ(pageTitle(work / "dom_broken.html"), "images-loaded 0 of " + std::to_string(figures));
}

}  // namespace
}  // namespace gvins::tools
