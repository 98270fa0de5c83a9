// gnss.pos reader/writer: round trips (7 and 13 columns), the real Wuhan RTK file, and the bad-input policy.

#include "gvins/common/io/gnss_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "gvins/common/rotation.h"
#include "io_test_util.h"

namespace gvins {
namespace {

using test::expectBadLinesRejected;
using test::expectInputError;
using test::freshDir;
using test::writeText;

std::vector<GnssFix> sampleFixes(bool velocity) {
  std::vector<GnssFix> out;
  for (int i = 0; i < 50; ++i) {
    GnssFix f;
    f.t = fromWeekSow(2100, 357473.0 + i) + (i == 7 ? 123456789 : 0);
    f.position = Geodetic{(30.4604325443 + 1e-5 * i) * kDegToRad, (-179.9999 + 1e-4 * i) * kDegToRad, 23.0 + 0.1 * i};
    if (i == 10) f.position = Geodetic{-89.99 * kDegToRad, 180.0 * kDegToRad, -30.0};
    f.std_ned = Eigen::Vector3d(0.008 + 1e-4 * i, 0.011, 0.036);
    if (velocity) {
      f.velocity_ned = Eigen::Vector3d(1.0 / 3.0, -2.5, 0.01 * i);
      f.velocity_std_ned = Eigen::Vector3d(0.01, 0.02, 0.03);
    }
    out.push_back(f);
  }
  return out;
}

TEST(GnssFile, RoundTrip7And13Columns) {
  const std::string dir = freshDir("gnss_rt");
  for (bool velocity : {false, true}) {
    const std::vector<GnssFix> in = sampleFixes(velocity);
    writeGnssFile(dir + "/gnss.pos", in);
    const ReadResult<GnssFix> out = readGnssFile(dir + "/gnss.pos", TimeReadOptions{2100});
    ASSERT_EQ(out.records.size(), in.size());
    EXPECT_EQ(out.report.total(), 0u);
    for (std::size_t i = 0; i < in.size(); ++i) {
      const GnssFix& a = in[i];
      const GnssFix& b = out.records[i];
      EXPECT_EQ(b.t, a.t);
      // 12 decimals of a degree: < 1e-12 deg = 1.7e-14 rad (0.1 µm); height 6 decimals.
      EXPECT_NEAR(b.position.lat, a.position.lat, 1e-14);
      EXPECT_NEAR(b.position.lon, a.position.lon, 1e-14);
      EXPECT_NEAR(b.position.h, a.position.h, 1e-6);
      EXPECT_EQ(b.std_ned, a.std_ned);
      EXPECT_EQ(b.state, GnssFixState::kFixed);
      EXPECT_EQ(b.velocity_ned, a.velocity_ned);
      EXPECT_EQ(b.velocity_std_ned, a.velocity_std_ned);
    }
  }
}

TEST(GnssFile, WriterRejectsMixedVelocity) {
  std::vector<GnssFix> f = sampleFixes(true);
  f[3].velocity_ned.reset();
  expectInputError([&] { writeGnssFile(freshDir("gnss_mixed") + "/gnss.pos", f); }, {"gnss.pos", "velocity_ned"});
}

TEST(GnssFile, SigmaZeroIsCountedAndSkipped) {
  const std::string dir = freshDir("gnss_sigma0");
  const std::string path = writeText(dir, "gnss.pos",
                                     "# sow lat lon h sn se sd\r\n"
                                     "10 30.5 114.4 20 0.01 0.01 0.03\r\n"
                                     "11 30.5 114.4 20 0.00 0.01 0.03\r\n"
                                     "12 30.5 114.4 20 0.01 0.01 0\r\n"
                                     "12 30.5 114.4 20 0.01 0.01 0\r\n"  // duplicate of a σ = 0 line
                                     "13 30.5 114.4 20 0.01 0.01 0.03\r\n");
  const ReadResult<GnssFix> r = readGnssFile(path);
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[1].t, 13 * kNsPerSecond);
  EXPECT_EQ(r.report.count(read_warning::kGnssSigmaZero), 2u);
  EXPECT_EQ(r.report.count(read_warning::kDuplicateLine), 1u);
  ASSERT_GE(r.report.messages.size(), 2u);
  EXPECT_NE(r.report.messages[0].find("gnss.pos:3: sigma_north: must be > 0, got 0"), std::string::npos)
      << r.report.messages[0];
  EXPECT_NE(r.report.messages[1].find("gnss.pos:4: sigma_down"), std::string::npos) << r.report.messages[1];
}

TEST(GnssFile, VelocitySigmaZeroDropsVelocityOnly) {
  const std::string dir = freshDir("gnss_vsigma0");
  const std::string path = writeText(dir, "gnss.pos",
                                     "10 30.5 114.4 20 0.01 0.01 0.03 1 2 3 0.1 0.1 0.1\n"
                                     "11 30.5 114.4 20 0.01 0.01 0.03 1 2 3 0.1 0 0.1\n");
  const ReadResult<GnssFix> r = readGnssFile(path);
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_TRUE(r.records[0].velocity_ned.has_value());
  EXPECT_FALSE(r.records[1].velocity_ned.has_value());
  EXPECT_EQ(r.report.count(read_warning::kGnssVelocitySigmaZero), 1u);
}

TEST(GnssFile, BadInputNamesFileLineAndField) {
  const std::string dir = freshDir("gnss_bad");
  const char* good = "10 30.5 114.4 20 0.01 0.01 0.03\n";
  expectBadLinesRejected(dir, "gnss.pos", std::string("# comment\n") + good, "gnss.pos:3:",
                         [](const std::string& path) { readGnssFile(path); }, {
      {"11 30.5 114.4 20 0.01 0.01 -0.03", "sigma_down", "must be > 0, got -0.03"},
      {"11 90.5 114.4 20 0.01 0.01 0.03", "latitude", "[-90, 90]"},
      {"11 -90.000001 114.4 20 0.01 0.01 0.03", "latitude", "[-90, 90]"},
      {"11 30.5 180.2 20 0.01 0.01 0.03", "longitude", "[-180, 180]"},
      {"11 30.5 114.4 2e6 0.01 0.01 0.03", "height", "[-10000, 100000]"},
      {"11 30.5 114.4 20 0.01 nan 0.03", "sigma_east", "finite"},
      {"11 30.5 114.4 20 0.01 0.01 0.03 1", "columns", "got 8"},
      {"11 30.5 114.4 20 0.01 0.01 0.03 1 2 3 0.1 0.1 0.1", "columns", "got 13"},  // count changes
      {"11 30.5 114,4 20 0.01 0.01 0.03", "longitude", "not a number"},
      {"9 30.5 114.4 20 0.01 0.01 0.03", "sow", "backwards"},
      {"10 30.5 114.4 21 0.01 0.01 0.03", "sow", "duplicate timestamp"},
  });
  const std::string path = writeText(dir, "gnss.pos", "11 30.5 114.4 20 0.01 0.01 0.03 1 2 3 0.1 -0.1 0.1\n");
  expectInputError([&] { readGnssFile(path); }, {"gnss.pos:1:", "sigma_velocity_east", "must be > 0"});
}

// The first 60 lines of the real file ship with the repo, so a test on real data always runs.
TEST(GnssFile, LoadsWuhanHead) {
  const ReadResult<GnssFix> r = readGnssFile(std::string(GVINS_TEST_DATA_DIR) + "/io/wuhan_head.pos");
  ASSERT_EQ(r.records.size(), 60u);
  EXPECT_EQ(r.report.total(), 0u);
  EXPECT_EQ(r.records[0].t, 357473 * kNsPerSecond);
  EXPECT_NEAR(r.records[0].position.lat * kRadToDeg, 30.4604325443, 1e-12);
  EXPECT_NEAR(r.records[0].position.lon * kRadToDeg, 114.4725046685, 1e-12);
  EXPECT_DOUBLE_EQ(r.records[0].position.h, 23.0);
  EXPECT_EQ(r.records[0].std_ned, Eigen::Vector3d(0.008, 0.011, 0.036));
  EXPECT_EQ(r.records[59].t, (357473 + 59) * kNsPerSecond);
}

std::string findWuhanFile() {
  if (const char* env = std::getenv("GVINS_SHARED_DATA_DIR")) {
    const std::string p = std::string(env) + "/wuhan_rtk_1616s.pos";
    if (std::filesystem::exists(p)) return p;
  }
  // The main checkout sits beside shared/; helper worktrees sit one level deeper (wt/<branch>).
  for (const char* rel : {"/../shared/data/wuhan_rtk_1616s.pos", "/../../shared/data/wuhan_rtk_1616s.pos"}) {
    const std::string p = std::string(GVINS_SOURCE_DIR) + rel;
    if (std::filesystem::exists(p)) return p;
  }
  return "";
}

TEST(GnssFile, LoadsWuhanRtkFile) {
  const std::string path = findWuhanFile();
  if (path.empty()) {
    GTEST_SKIP() << "wuhan_rtk_1616s.pos not found beside the source tree (GVINS_SOURCE_DIR/../shared/data) or in "
                    "$GVINS_SHARED_DATA_DIR";
  }
  const ReadResult<GnssFix> r = readGnssFile(path);
  ASSERT_EQ(r.records.size(), 1616u);
  EXPECT_EQ(r.report.total(), 0u);
  int gaps = 0;
  for (std::size_t i = 1; i < r.records.size(); ++i) {
    const TimeNs dt = r.records[i].t - r.records[i - 1].t;
    if (dt == 2 * kNsPerSecond) {
      ++gaps;
    } else {
      EXPECT_EQ(dt, kNsPerSecond) << i;
    }
  }
  EXPECT_EQ(gaps, 1);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  for (const GnssFix& f : r.records) {
    mean += f.std_ned;
    max = max.cwiseMax(f.std_ned);
  }
  mean /= static_cast<double>(r.records.size());
  EXPECT_NEAR(mean.x(), 0.0096, 5e-5);
  EXPECT_NEAR(mean.y(), 0.0130, 5e-5);
  EXPECT_NEAR(mean.z(), 0.0378, 5e-5);
  EXPECT_NEAR(max.x(), 0.017, 1e-9);
  EXPECT_NEAR(max.y(), 0.045, 1e-9);
  EXPECT_NEAR(max.z(), 0.078, 1e-9);
  EXPECT_EQ(r.records.front().t, 357473 * kNsPerSecond);
  EXPECT_EQ(r.records.back().t, 359089 * kNsPerSecond);
}

}  // namespace
}  // namespace gvins
