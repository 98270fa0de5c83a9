// Formats of the i2Nav family besides our own defaults: the 9-column OB_GINS imu.txt (two wheel speeds), the
// 8-column OB_GINS IMU-error file, and the binary IMU format of the i2Nav GINS datasets (7 little-endian doubles).

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "gvins/common/io/dataset_reader.h"
#include "gvins/common/io/imu_error_record.h"
#include "gvins/common/io/imu_file.h"
#include "gvins/common/io/sensors_config.h"
#include "gvins/common/units.h"
#include "io_test_util.h"

namespace gvins {
namespace {

using test::expectInputError;
using test::freshDir;
using test::fileBytes;
using test::writeText;

// Little-endian bytes of doubles, written by hand so that the test does not depend on the reader's own encoder.
std::string leBytes(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) {
    uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    for (int k = 0; k < 8; ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xFF));
  }
  return out;
}

TEST(IoFormats, ObGinsNineColumnImuUsesColumnEightAsSpeed) {
  // Before: "expected 7 or 8 columns, got 9".
  const std::string dir = freshDir("fmt_imu9");
  const std::string path = writeText(dir, "imu.txt",
                                     "100.000 1e-4 2e-4 3e-4 0.1 0.2 0.098 2.5 2.7\n"
                                     "100.005 1e-4 2e-4 3e-4 0.1 0.2 0.098 2.6 2.8\n");
  const ReadResult<ImuSample> r = readImuFile(path);
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[0].odometer_speed.value_or(-1.0), 2.5);
  EXPECT_EQ(r.records[1].odometer_speed.value_or(-1.0), 2.6);
  EXPECT_EQ(r.records[1].dvel.z(), 0.098);
  // The 9th column is checked like every other.
  const std::string bad = writeText(dir, "bad.txt", "100.000 1e-4 2e-4 3e-4 0.1 0.2 0.098 2.5 nan\n");
  expectInputError([&] { readImuFile(bad); }, {"bad.txt:1:", "wheel_speed_2", "finite"});
  const std::string mixed = writeText(dir, "mixed.txt", "100.000 1 2 3 4 5 6 2.5 2.7\n100.005 1 2 3 4 5 6 2.5\n");
  expectInputError([&] { readImuFile(mixed); }, {"mixed.txt:2:", "columns", "as on the first line"});
}

TEST(IoFormats, ObGinsEightColumnImuErrorFile) {
  // OB_GINS writes SOW, gyro bias (deg/h), accel bias (mGal), odometer scale error. Before: "7 or 13 columns".
  const std::string dir = freshDir("fmt_err8");
  const std::string path = writeText(dir, "imu_err.txt", "100 36 0 0 1000 0 0 0.0125\n101 36 0 0 1000 0 0 0.0130\n");
  const ReadResult<ImuErrorRecord> r = readImuErrorFile(path);
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_NEAR(r.records[0].bias.gyro.x(), 36.0 * kDegPerHour, 1e-18);
  EXPECT_NEAR(r.records[0].bias.accel.x(), 1000.0 * 1e-5, 1e-18);
  EXPECT_EQ(r.records[1].odometer_scale.value_or(-1.0), 0.0130);
  EXPECT_FALSE(r.records[0].gyro_scale.has_value());
  // Round trip through the writer keeps the layout.
  writeImuErrorFile(dir + "/back.txt", r.records);
  const ReadResult<ImuErrorRecord> back = readImuErrorFile(dir + "/back.txt");
  ASSERT_EQ(back.records.size(), 2u);
  EXPECT_EQ(back.records[1].odometer_scale, r.records[1].odometer_scale);
}

TEST(IoFormats, BinaryImuReadsSevenLittleEndianDoubles) {
  const std::string dir = freshDir("fmt_bin");
  const std::string path = writeText(dir, "imu.bin",
                                     leBytes({456300.004412, 1e-4, -2e-4, 3e-4, 0.01, -0.02, 0.049}) +
                                         leBytes({456300.009412, 2e-4, -3e-4, 4e-4, 0.02, -0.03, 0.048}));
  const ReadResult<ImuSample> r = readImuFile(path, ImuReadOptions{2100, 200.0});
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[0].t, fromWeekSow(2100, 456300.004412));
  EXPECT_EQ(r.records[1].dtheta, Eigen::Vector3d(2e-4, -3e-4, 4e-4));
  EXPECT_EQ(r.records[1].dvel, Eigen::Vector3d(0.02, -0.03, 0.048));
  EXPECT_NEAR(r.records[1].dt, 0.005, 1e-9);
  EXPECT_FALSE(r.records[0].odometer_speed.has_value());

  // The writer produces the same bytes.
  writeImuBinaryFile(dir + "/back.bin", r.records);
  EXPECT_EQ(fileBytes(dir + "/back.bin"), fileBytes(path));
}

TEST(IoFormats, BinaryImuBadRecordsNameTheRecord) {
  const std::string dir = freshDir("fmt_bin_bad");
  const std::string one = leBytes({100.0, 0, 0, 0, 0, 0, 0.049});
  expectInputError([&] { readImuFile(writeText(dir, "t.bin", one + one.substr(0, 20))); },
                   {"t.bin:2:", "truncated record: 20 of 56 bytes"});
  expectInputError([&] { readImuFile(writeText(dir, "n.bin", one + leBytes({100.005, 0, 0, std::nan(""), 0, 0, 0}))); },
                   {"n.bin:2:", "dtheta_z", "finite"});
  expectInputError([&] { readImuFile(writeText(dir, "s.bin", leBytes({-1.0, 0, 0, 0, 0, 0, 0}))); },
                   {"s.bin:1:", "sow", "out of range"});
  expectInputError([&] { readImuFile(writeText(dir, "b.bin", one + leBytes({99.0, 0, 0, 0, 0, 0, 0}))); },
                   {"b.bin:2:", "sow", "time goes backwards"});
  expectInputError([&] { readImuFile(writeText(dir, "e.bin", "")); }, {"e.bin", "no IMU samples"});
}

TEST(IoFormats, DatasetFolderReadsImuBin) {
  const std::string dir = freshDir("fmt_dataset_bin");
  SensorsConfig sensors;
  sensors.imu.rate_hz = 200.0;
  writeSensorsConfig(dir + "/sensors.yaml", sensors);
  writeText(dir, "imu.bin", leBytes({100.0, 0, 0, 0, 0, 0, 0.049}) + leBytes({100.005, 0, 0, 0, 0, 0, 0.049}));
  {
    DatasetReader reader(dir);
    EXPECT_EQ(reader.imu().size(), 2u);
  }
  writeText(dir, "imu.txt", "100.0 0 0 0 0 0 0.049\n");
  expectInputError([&] { DatasetReader r(dir); }, {"both imu.txt and imu.bin"});
}

}  // namespace
}  // namespace gvins
