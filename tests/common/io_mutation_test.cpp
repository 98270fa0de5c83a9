// Robustness of the text readers: seeded random corruptions of valid files must either load into
// well-formed records (finite values, strictly increasing times) or throw InputError naming the file —
// never crash, never another exception, never garbage.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gvins/common/io/gnss_file.h"
#include "gvins/common/io/imu_error_record.h"
#include "gvins/common/io/imu_file.h"
#include "gvins/common/io/nav_record.h"
#include "gvins/common/io/odometer_file.h"
#include "gvins/common/rotation.h"
#include "io_test_util.h"

namespace gvins {
namespace {

std::string mutate(std::string text, std::mt19937_64& rng) {
  static const std::string kAlphabet = "0123456789.-+eEnaif# \t\r\nx,";
  std::uniform_int_distribution<int> edits(1, 4);
  const int n = edits(rng);
  for (int k = 0; k < n && !text.empty(); ++k) {
    const std::size_t pos = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
    const char c = kAlphabet[std::uniform_int_distribution<std::size_t>(0, kAlphabet.size() - 1)(rng)];
    switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
      case 0: text[pos] = c; break;
      case 1: text.insert(pos, 1, c); break;
      default: text.erase(pos, 1); break;
    }
  }
  return text;
}

template <class Record, class Reader, class Check>
void fuzz(const std::string& name, const std::string& valid, Reader read, Check check, std::uint64_t seed) {
  const std::string dir = test::freshDir("mutation_" + name);
  std::mt19937_64 rng(seed);
  int loaded = 0;
  int rejected = 0;
  for (int i = 0; i < 150; ++i) {
    const std::string path = test::writeText(dir, name, mutate(valid, rng));
    try {
      const ReadResult<Record> r = read(path);
      for (std::size_t k = 0; k < r.records.size(); ++k) {
        check(r.records[k]);
        if (k > 0) {
          ASSERT_GT(r.records[k].t, r.records[k - 1].t) << test::fileBytes(path);
        }
      }
      ++loaded;
    } catch (const InputError& e) {
      ASSERT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      ++rejected;
    }
  }
  // Both outcomes must occur, or the corruption is not exercising the checks.
  EXPECT_GT(loaded, 10);
  EXPECT_GT(rejected, 10);
}

TEST(IoMutation, ImuFile) {
  const std::string valid =
      "# imu\n1.000 1e-4 2e-4 3e-4 0.1 0.2 9.8e-2\n1.005 1e-4 2e-4 3e-4 0.1 0.2 9.8e-2\n"
      "1.010 1e-4 2e-4 3e-4 0.1 0.2 9.8e-2\n1.015 -1e-4 2e-4 3e-4 0.1 0.2 9.8e-2\n";
  fuzz<ImuSample>(
      "imu.txt", valid, [](const std::string& p) { return readImuFile(p); },
      [](const ImuSample& s) {
        ASSERT_TRUE(s.dtheta.allFinite() && s.dvel.allFinite());
        ASSERT_GT(s.dt, 0.0);
      },
      1);
}

TEST(IoMutation, GnssFile) {
  const std::string valid =
      "357473.000 30.4604325443 114.4725046685 23.000 0.008 0.011 0.036\r\n"
      "357474.000 30.4604325969 114.4725044382 22.981 0.008 0.011 0.036\r\n"
      "357475.000 30.4604328642 114.4725014417 23.018 0.008 0.011 0.036\r\n";
  fuzz<GnssFix>(
      "gnss.pos", valid, [](const std::string& p) { return readGnssFile(p); },
      [](const GnssFix& f) {
        ASSERT_LE(std::abs(f.position.lat), kPi / 2);
        ASSERT_LE(std::abs(f.position.lon), kPi);
        ASSERT_TRUE(std::isfinite(f.position.h));
        ASSERT_GT(f.std_ned.minCoeff(), 0.0);
        ASSERT_TRUE(f.std_ned.allFinite());
      },
      2);
}

TEST(IoMutation, NavOdometerAndImuErrorFiles) {
  fuzz<NavRecord>(
      "truth.nav", "2100 10.0 30.1 114.2 20.5 1 2 3 0.5 -0.5 359.5\n2100 10.1 30.1 114.2 20.5 1 2 3 0.5 -0.5 0.5\n",
      [](const std::string& p) { return readNavFile(p); },
      [](const NavRecord& r) { ASSERT_TRUE(r.v_ned.allFinite() && r.roll_pitch_yaw.allFinite()); }, 3);
  fuzz<OdometerSample>(
      "odometer.txt", "10.00 1.5 1.4 1.6\n10.01 1.5 1.4 1.6\n10.02 1.5 1.4 1.6\n",
      [](const std::string& p) { return readOdometerFile(p); },
      [](const OdometerSample& s) { ASSERT_TRUE(std::isfinite(s.speed)); }, 4);
  fuzz<ImuErrorRecord>(
      "imu_err.txt", "1.0 87 202 145 -400 60 -790\n1.5 88 203 146 -401 61 -791\n",
      [](const std::string& p) { return readImuErrorFile(p); },
      [](const ImuErrorRecord& r) { ASSERT_TRUE(r.bias.gyro.allFinite() && r.bias.accel.allFinite()); }, 5);
}

}  // namespace
}  // namespace gvins
