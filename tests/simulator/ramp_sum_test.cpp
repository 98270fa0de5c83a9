// The route profile's ramp sums (simulator/src/route_profile.h) evaluate only the ramps around x, and must give the
// same bits as the plain sum over every ramp: on a 6 h route's plan (hundreds of ramps each), at the ramps' own
// ends and in between, and on ramps out of order (where the plain sum is what runs).

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../../simulator/src/route_profile.h"
#include "gvins/simulator/scenario.h"

namespace gvins::sim::detail {
namespace {

uint64_t bits(double v) {
  uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// Every ramp end, a point just inside and just outside each, and random points over the span.
std::vector<double> probes(const RampSum& sum, double span, uint32_t seed) {
  std::vector<double> x;
  for (const Ramp& r : sum.ramps()) {
    for (double e : {r.x0, r.x1}) x.insert(x.end(), {e, std::nextafter(e, -1e300), std::nextafter(e, 1e300)});
    x.push_back(0.5 * (r.x0 + r.x1));
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, span + 10.0);
  for (int i = 0; i < 20000; ++i) x.push_back(u(rng));
  return x;
}

void expectSameBits(const RampSum& sum, double span, uint32_t seed) {
  int checked = 0;
  for (double x : probes(sum, span, seed)) {
    ASSERT_EQ(bits(sum.value(x)), bits(sum.valueAllRamps(x))) << "value at " << x;
    ASSERT_EQ(bits(sum.derivative(x)), bits(sum.derivativeAllRamps(x))) << "derivative at " << x;
    ASSERT_EQ(bits(sum.secondDerivative(x)), bits(sum.secondDerivativeAllRamps(x))) << "second derivative at " << x;
    ++checked;
  }
  EXPECT_GT(checked, 20000);
}

TEST(RampSum, SixHourPlanGivesTheBitsOfThePlainSum) {
  const Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/tools/memory/long_drive_6h.yaml");
  const SegmentPlan plan = planSegments(sc);
  ASSERT_GT(plan.speed.ramps().size(), 500u);
  ASSERT_GT(plan.curvature.ramps().size(), 500u);
  expectSameBits(plan.speed, plan.end_time, 1);
  const Ramp& last = plan.curvature.ramps().back();
  expectSameBits(plan.curvature, last.x1, 2);
}

TEST(RampSum, WithoutRampsItIsTheInitialValue) {
  RampSum none;
  EXPECT_EQ(none.value(3.0), 0.0);
  EXPECT_EQ(none.derivative(3.0), 0.0);
  none.setInitial(1.25);
  EXPECT_EQ(none.value(-7.0), 1.25);
  EXPECT_EQ(none.secondDerivative(-7.0), 0.0);
}

TEST(RampSum, RampsOutOfOrderAndOverlappingGiveTheBitsOfThePlainSum) {
  RampSum sum;
  sum.add({10.0, 20.0, 0.0, 3.0});
  sum.add({5.0, 12.0, 3.0, -1.0});  // starts before the previous one: not in order
  sum.add({15.0, 15.5, -1.0, 2.0});
  sum.setInitial(0.7);
  expectSameBits(sum, 25.0, 3);
  EXPECT_DOUBLE_EQ(sum.value(100.0), 0.7 + 3.0 - 4.0 + 3.0);
}

TEST(RampSum, OverlappingRampsInOrderWithTheInitialValueSetLast) {
  RampSum sum;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double x = 0.0;
  for (int i = 0; i < 500; ++i) {
    x += 2.0 * u(rng);
    sum.add({x, x + 3.5 + i * 0.01, u(rng) - 0.5, u(rng) - 0.5});  // in order, each overlapping the next ones
  }
  sum.setInitial(-2.5);
  expectSameBits(sum, x + 10.0, 5);
}

}  // namespace
}  // namespace gvins::sim::detail
