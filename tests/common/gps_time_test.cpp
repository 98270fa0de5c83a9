#include "gvins/common/gps_time.h"

#include <gtest/gtest.h>

namespace gvins {
namespace {

TEST(GpsTime, WeekSowRoundTrip) {
  const TimeNs t = fromWeekSow(2200, 357473.004082);
  const GpsWeekSow ws = toWeekSow(t);
  EXPECT_EQ(ws.week, 2200);
  EXPECT_NEAR(ws.sow, 357473.004082, 1e-9);
  EXPECT_EQ(t, 2200LL * kNsPerWeek + 357473'004'082'000LL);
}

TEST(GpsTime, UtcToGpsUsesEighteenLeapSeconds) {
  // 2020-01-01T00:00:00Z is Unix 1577836800; GPS week 2086, SOW 259218 (Wednesday 00:00:18 GPS).
  const TimeNs t = gpsFromUnixUtc(1577836800.0);
  const GpsWeekSow ws = toWeekSow(t);
  EXPECT_EQ(ws.week, 2086);
  EXPECT_NEAR(ws.sow, 259218.0, 1e-6);
  EXPECT_NEAR(unixUtcFromGps(t), 1577836800.0, 1e-6);
}

TEST(GpsTime, SowUnwrapperHandlesWeekRollover) {
  SowUnwrapper u(1000);
  const TimeNs a = u.toTime(604799.5);
  const TimeNs b = u.toTime(0.5);
  EXPECT_EQ(b - a, kNsPerSecond);
  EXPECT_EQ(toWeekSow(b).week, 1001);
}

TEST(GpsTime, SecondsNsConversionRounds) {
  EXPECT_EQ(secondsToNs(0.005), 5'000'000);
  EXPECT_EQ(secondsToNs(-1.5), -1'500'000'000);
  EXPECT_DOUBLE_EQ(nsToSeconds(1'500'000'000), 1.5);
}

}  // namespace
}  // namespace gvins
