// odometer.txt, cam0.txt, .nav, imu_err and gvins.std files: round trips and the bad-input policy of each header.

#include <gtest/gtest.h>

#include <filesystem>

#include "gvins/common/io/camera_file.h"
#include "gvins/common/io/imu_error_record.h"
#include "gvins/common/io/nav_record.h"
#include "gvins/common/io/nav_sigma_record.h"
#include "gvins/common/io/odometer_file.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"
#include "io_test_util.h"

namespace gvins {
namespace {

using test::expectBadFilesRejected;
using test::expectBadLinesRejected;
using test::expectInputError;
using test::freshDir;
using test::writeText;

TEST(OdometerFile, RoundTripWithAndWithoutWheelSpeeds) {
  const std::string dir = freshDir("odo_rt");
  for (std::size_t wheels : {0u, 2u, 4u}) {
    std::vector<OdometerSample> in;
    for (int i = 0; i < 30; ++i) {
      OdometerSample s;
      s.t = fromWeekSow(2000, 1000.0 + 0.02 * i);
      s.speed = 1.0 / 7.0 * i - 1.0;
      for (std::size_t w = 0; w < wheels; ++w) s.wheel_speeds.push_back(s.speed + 0.001 * static_cast<double>(w));
      in.push_back(s);
    }
    writeOdometerFile(dir + "/odometer.txt", in);
    const ReadResult<OdometerSample> out = readOdometerFile(dir + "/odometer.txt", TimeReadOptions{2000});
    ASSERT_EQ(out.records.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      EXPECT_EQ(out.records[i].t, in[i].t);
      EXPECT_EQ(out.records[i].speed, in[i].speed);
      EXPECT_EQ(out.records[i].wheel_speeds, in[i].wheel_speeds);
    }
  }
}

TEST(OdometerFile, BadInputNamesFileLineAndField) {
  const std::string dir = freshDir("odo_bad");
  expectBadFilesRejected(dir, "odometer.txt", [](const std::string& path) { readOdometerFile(path); }, {
      {"1\n", "odometer.txt:1:", "columns", "2 or more"},
      {"1 2\n2 3 4\n", "odometer.txt:2:", "columns", "got 3"},
      {"1 2 inf\n", "odometer.txt:1:", "wheel_speed_1", "finite"},
      {"1 fast\n", "odometer.txt:1:", "speed", "not a number"},
      {"1 2\n1 3\n", "odometer.txt:2:", "sow", "duplicate timestamp"},
      {"2 2\n1 3\n", "odometer.txt:2:", "sow", "backwards"},
  });
  const ReadResult<OdometerSample> r = readOdometerFile(writeText(dir, "odometer.txt", "1 2\n1 2\n2 2\n"));
  EXPECT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.report.count(read_warning::kDuplicateLine), 1u);
}

TEST(CameraFile, RoundTripAndPaths) {
  const std::string dir = freshDir("cam_rt");
  std::vector<ImageFrame> in(3);
  in[0].t = fromWeekSow(0, 100.05);
  in[0].path = "/elsewhere/frames/a.png";  // only the file name is written
  in[1].t = fromWeekSow(0, 100.10);        // no path: named from its time
  in[2].t = fromWeekSow(0, 100.15);
  in[2].path = "c.png";
  writeCameraFile(dir + "/cam0.txt", in);
  const ReadResult<ImageFrame> out = readCameraFile(dir + "/cam0.txt");
  ASSERT_EQ(out.records.size(), 3u);
  const std::filesystem::path cam0 = std::filesystem::path(dir) / "cam0";
  EXPECT_EQ(out.records[0].path, (cam0 / "a.png").string());
  EXPECT_EQ(out.records[1].path, (cam0 / "100.100000000.png").string());
  EXPECT_EQ(out.records[2].path, (cam0 / "c.png").string());
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(out.records[i].t, in[i].t);
    EXPECT_EQ(out.records[i].image, nullptr);
  }
  CameraReadOptions o;
  o.image_dir = "/data/images";
  EXPECT_EQ(readCameraFile(dir + "/cam0.txt", o).records[2].path, "/data/images/c.png");
  o.check_files = true;
  expectInputError([&] { readCameraFile(dir + "/cam0.txt", o); }, {"cam0.txt:3:", "image", "not found"});
  std::filesystem::create_directories(cam0);
  for (const char* name : {"a.png", "100.100000000.png", "c.png"}) writeText(cam0.string(), name, "x");
  o.image_dir.clear();
  EXPECT_EQ(readCameraFile(dir + "/cam0.txt", o).records.size(), 3u);
}

TEST(CameraFile, BadInputNamesFileLineAndField) {
  const std::string dir = freshDir("cam_bad");
  expectBadFilesRejected(dir, "cam0.txt", [](const std::string& path) { readCameraFile(path); }, {
      {"1 a.png extra\n", "cam0.txt:1:", "columns", "got 3"},
      {"1\n", "cam0.txt:1:", "columns", "got 1"},
      {"x a.png\n", "cam0.txt:1:", "sow", "not a number"},
      {"1 -5.png\n", "cam0.txt:1:", "image", "must not start with '-'"},
      {"1 /abs/a.png\n", "cam0.txt:1:", "image", "relative"},
      {"1 ../a.png\n", "cam0.txt:1:", "image", "'..'"},
      {"1 a.png\n1 b.png\n", "cam0.txt:2:", "sow", "duplicate timestamp"},
      {"2 a.png\n1 b.png\n", "cam0.txt:2:", "sow", "backwards"},
  });
  const ReadResult<ImageFrame> r = readCameraFile(writeText(dir, "cam0.txt", "1 a.png\n1 a.png\n2 b.png\n"));
  EXPECT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.report.count(read_warning::kDuplicateLine), 1u);
}

TEST(NavFile, RoundTrip) {
  const std::string dir = freshDir("nav_rt");
  std::vector<NavRecord> in;
  for (int i = 0; i < 40; ++i) {
    NavRecord r;
    r.t = fromWeekSow(2200, 357473.0 + 0.05 * i);
    r.position = Geodetic{(30.46 + 1e-6 * i) * kDegToRad, (114.47 - 1e-6 * i) * kDegToRad, 20.0 + 0.001 * i};
    r.v_ned = Eigen::Vector3d(1.0 / 3.0, -0.5 * i, 0.01);
    r.roll_pitch_yaw = Eigen::Vector3d(0.01 * i - 0.2, 0.02, 6.0 + 0.01 * i);  // yaw wraps past 2π
    in.push_back(r);
  }
  writeNavFile(dir + "/truth.nav", in);
  const ReadResult<NavRecord> out = readNavFile(dir + "/truth.nav");  // week comes from the file
  ASSERT_EQ(out.records.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const NavRecord& a = in[i];
    const NavRecord& b = out.records[i];
    EXPECT_EQ(b.t, a.t);
    EXPECT_NEAR(b.position.lat, a.position.lat, 1e-14);
    EXPECT_NEAR(b.position.lon, a.position.lon, 1e-14);
    EXPECT_NEAR(b.position.h, a.position.h, 1e-6);
    EXPECT_NEAR((b.v_ned - a.v_ned).norm(), 0.0, 1e-9);
    EXPECT_NEAR(b.roll_pitch_yaw.x(), a.roll_pitch_yaw.x(), 1e-10);
    EXPECT_NEAR(b.roll_pitch_yaw.y(), a.roll_pitch_yaw.y(), 1e-10);
    EXPECT_NEAR(wrapToPi(b.roll_pitch_yaw.z() - a.roll_pitch_yaw.z()), 0.0, 1e-10);
    EXPECT_GE(b.roll_pitch_yaw.z(), 0.0);
    EXPECT_LT(b.roll_pitch_yaw.z(), 2.0 * kPi);
  }
}

TEST(NavFile, WeekOptionOutOfRangeIsAnError) {
  const std::string path = writeText(freshDir("nav_weekopt"), "gvins.nav", "0 1 30 114 20 0 0 0 0 0 90\n");
  expectInputError([&] { readNavFile(path, TimeReadOptions{20000}); }, {"gvins.nav", "week", "[0, 10000]"});
}

TEST(NavFile, WeekZeroPlaceholderUsesOption) {
  const std::string dir = freshDir("nav_week0");
  const std::string path =
      writeText(dir, "gvins.nav", "0 604799.5 30 114 20 0 0 0 0 0 90\n0 0.5 30 114 20 0 0 0 0 0 -90\n");
  const ReadResult<NavRecord> r = readNavFile(path, TimeReadOptions{2100});
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[0].t, fromWeekSow(2100, 604799.5));
  EXPECT_EQ(r.records[1].t, fromWeekSow(2101, 0.5));
  EXPECT_NEAR(r.records[1].roll_pitch_yaw.z(), -kPi / 2.0, 1e-15);
}

TEST(NavFile, BadInputNamesFileLineAndField) {
  const std::string dir = freshDir("nav_bad");
  expectBadLinesRejected(dir, "truth.nav", "2100 5 30 114 20 0 0 0 0 0 0\n", "truth.nav:2:",
                         [](const std::string& path) { readNavFile(path); }, {
      {"2100 10 30 114 20 0 0 0 0 0", "columns", "got 10"},
      {"-1 10 30 114 20 0 0 0 0 0 0", "week", "integer in [0, 10000]"},
      {"2100.5 10 30 114 20 0 0 0 0 0 0", "week", "integer in [0, 10000]"},
      {"21000 10 30 114 20 0 0 0 0 0 0", "week", "integer in [0, 10000]"},
      {"2100 604800 30 114 20 0 0 0 0 0 0", "sow", "out of range"},
      {"2100 10 95 114 20 0 0 0 0 0 0", "latitude", "[-90, 90]"},
      {"2100 10 30 -181 20 0 0 0 0 0 0", "longitude", "[-180, 180]"},
      {"2100 10 30 114 20 0 0 0 190 0 0", "roll", "[-180, 180]"},
      {"2100 10 30 114 20 0 0 0 0 91 0", "pitch", "[-90, 90]"},
      {"2100 10 30 114 20 0 0 0 0 0 361", "yaw", "[-180, 360]"},
      {"2100 10 30 114 20 0 NaN 0 0 0 0", "velocity_east", "finite"},
      {"2100 4 30 114 20 0 0 0 0 0 0", "sow", "backwards"},
  });
}

TEST(ImuErrorFile, RoundTripInDatasheetUnits) {
  const std::string dir = freshDir("imuerr_rt");
  for (bool scale : {false, true}) {
    std::vector<ImuErrorRecord> in;
    for (int i = 0; i < 20; ++i) {
      ImuErrorRecord r;
      r.t = fromWeekSow(0, 357473.004082 + 0.05 * i);
      r.bias.gyro = Eigen::Vector3d(87.0, 202.0, 145.0 + i) * kDegPerHour;
      r.bias.accel = Eigen::Vector3d(-400.0, 60.0, -790.0 - i) * kMilliGal;
      if (scale) {
        r.gyro_scale = Eigen::Vector3d(100.0, -200.0, 300.0) * kPpm;
        r.accel_scale = Eigen::Vector3d(-50.0, 0.0, 1000.0) * kPpm;
      }
      in.push_back(r);
    }
    writeImuErrorFile(dir + "/imu_err.txt", in);
    // The file is in deg/h and mGal, as the i2Nav tools write it.
    EXPECT_NE(test::fileBytes(dir + "/imu_err.txt").find("357473.004082000 8.7000000000000000e+01"),
              std::string::npos);
    const ReadResult<ImuErrorRecord> out = readImuErrorFile(dir + "/imu_err.txt");
    ASSERT_EQ(out.records.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      EXPECT_EQ(out.records[i].t, in[i].t);
      EXPECT_NEAR((out.records[i].bias.gyro - in[i].bias.gyro).norm(), 0.0, 1e-18);
      EXPECT_NEAR((out.records[i].bias.accel - in[i].bias.accel).norm(), 0.0, 1e-18);
      ASSERT_EQ(out.records[i].gyro_scale.has_value(), scale);
      if (scale) {
        EXPECT_NEAR((*out.records[i].gyro_scale - *in[i].gyro_scale).norm(), 0.0, 1e-18);
        EXPECT_NEAR((*out.records[i].accel_scale - *in[i].accel_scale).norm(), 0.0, 1e-18);
      }
    }
  }
}

TEST(ImuErrorFile, BadInputNamesFileLineAndField) {
  const std::string dir = freshDir("imuerr_bad");
  expectBadLinesRejected(dir, "imu_err.txt", "1 1 2 3 4 5 6\n", "imu_err.txt:2:",
                         [](const std::string& path) { readImuErrorFile(path); }, {
      {"2 1 2 3 4 5 6 7", "columns", "got 8"},
      {"2 1 2 3 4 5 6 7 8 9 10 11 12", "columns", "got 13"},  // changes from 7
      {"2 1 2 3 4 5 inf", "accel_bias_z", "finite"},
      {"2 1 2 3 4 5 --6", "accel_bias_z", "not a number"},
      {"1 1 2 3 4 5 7", "sow", "duplicate timestamp"},
  });
}

TEST(NavSigmaFile, RoundTripIsExactInItsUnits) {
  const std::string dir = freshDir("std_rt");
  std::vector<NavSigmaRecord> in(2);
  for (int i = 0; i < 2; ++i) {
    NavSigmaRecord& r = in[i];
    r.t = fromWeekSow(2200, 357500.0 + i);
    r.position_ned = Eigen::Vector3d(0.5, 0.25, 0.125) * (i + 1);  // binary fractions: exact in the text
    r.velocity_ned = Eigen::Vector3d(0.002, 0.003, 0.004);
    r.roll_pitch_yaw = Eigen::Vector3d(0.01, 0.02, 0.3) * kDegToRad;
    r.gyro_bias = Eigen::Vector3d(1.0, 2.0, 3.0) * kDegPerHour;
    r.accel_bias = Eigen::Vector3d(100.0, 200.0, 300.0) * kMilliGal;
  }
  writeNavSigmaFile(dir + "/gvins.std", in);
  const std::string text = test::fileBytes(dir + "/gvins.std");
  // The file's units: m, m/s, deg, deg/h, mGal, 16 columns.
  EXPECT_NE(text.find("357500.000000000 5.0000000000000000e-01 2.5000000000000000e-01 1.2500000000000000e-01 "
                      "2.0000000000000000e-03"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(" 1.0000000000000000e+00 2.0000000000000000e+00 3.0000000000000000e+00 1.0000000000000000e+02"),
            std::string::npos)
      << text;
  const ReadResult<NavSigmaRecord> out = readNavSigmaFile(dir + "/gvins.std", TimeReadOptions{2200});
  ASSERT_EQ(out.records.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(out.records[i].t, in[i].t);
    EXPECT_EQ(out.records[i].position_ned, in[i].position_ned);
    EXPECT_EQ(out.records[i].velocity_ned, in[i].velocity_ned);
    EXPECT_TRUE(out.records[i].roll_pitch_yaw.isApprox(in[i].roll_pitch_yaw, 1e-15));
    EXPECT_TRUE(out.records[i].gyro_bias.isApprox(in[i].gyro_bias, 1e-15));
    EXPECT_TRUE(out.records[i].accel_bias.isApprox(in[i].accel_bias, 1e-15));
  }
}

TEST(NavSigmaFile, BadInputNamesFileLineAndField) {
  const std::string dir = freshDir("std_bad");
  const std::string good = "1 0.01 0.01 0.02 0.001 0.001 0.001 0.01 0.01 0.1 1 1 1 100 100 100\n";
  expectInputError([&] { readNavSigmaFile(writeText(dir, "a.std", good + "2 0.01 0.01\n")); }, {"a.std:2:", "16"});
  expectInputError([&] { readNavSigmaFile(writeText(dir, "b.std", good + "2 0.01 -0.01 0.02 0.001 0.001 0.001 0.01 "
                                                                           "0.01 0.1 1 1 1 100 100 100\n")); },
                   {"b.std:2:", "sigma_east", "negative"});
  expectInputError([&] { readNavSigmaFile(writeText(dir, "c.std", good + "0.5" + good.substr(1))); }, {"c.std:2:"});
  // An identical line is a counted warning and skipped, as in every file.
  const ReadResult<NavSigmaRecord> r = readNavSigmaFile(writeText(dir, "d.std", good + good));
  EXPECT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.report.count(read_warning::kDuplicateLine), 1u);
}

}  // namespace
}  // namespace gvins
