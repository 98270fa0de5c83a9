// The streamed simulation (SimulatorStorage::kStreamed, TruthStorage::kStreamed: doc/memory.md) against the whole
// one: the truth sample for sample and the measurement stream record for record, bit for bit, on scenarios that
// exercise the clock artefacts and a separate odometer (ci_imu_gaps), a driven route with the odometer in imu.txt
// and GNSS fix states (ci_degraded), and GNSS outages the stream must look across (ci_outage).
#include <cstring>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/simulator/truth_trajectory.h"

namespace gvins::sim {
namespace {

Scenario scenario(const std::string& name) {
  return loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/" + name + ".yaml", GVINS_SOURCE_DIR);
}

template <typename T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool sameVector(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

bool sameState(const TruthState& a, const TruthState& b) {
  return a.t == b.t && sameBits(a.time, b.time) && sameBits(a.s, b.s) && sameBits(a.speed, b.speed) &&
         sameVector(a.p_w, b.p_w) && sameVector(a.v_w, b.v_w) && sameVector(a.omega_ib_b, b.omega_ib_b) &&
         sameVector(a.dvel_integrand, b.dvel_integrand) && sameVector(a.f_b, b.f_b) &&
         std::memcmp(a.R_w_b.data(), b.R_w_b.data(), sizeof(double) * 9) == 0;
}

class StreamedSimulation : public ::testing::TestWithParam<const char*> {};

TEST_P(StreamedSimulation, TruthIsTheWholeTruthSampleForSample) {
  const Scenario sc = scenario(GetParam());
  const TruthTrajectory whole(sc);
  // A 1 s window (the default is 120 s): the samples are forgotten as the test goes, and none is asked again.
  const TruthTrajectory streamed(sc, nullptr, nullptr, TruthStorage::kStreamed, 1.0);
  ASSERT_EQ(whole.duration(), streamed.duration());
  ASSERT_EQ(whole.totalDistance(), streamed.totalDistance());
  ASSERT_EQ(whole.cvodeSteps(), streamed.cvodeSteps());
  // The profile breaks (bisected on the fly when streamed) and the grid nodes.
  ASSERT_EQ(whole.breakpoints(0.0, whole.duration()), streamed.breakpoints(0.0, streamed.duration()));
  // Forward through the data: every grid sample, the points between, and derivatives (a step back and forth).
  const double h = 0.0025;
  long n = 0;
  for (double t = 0.0; t <= whole.duration(); t += h, ++n) {
    ASSERT_TRUE(sameState(whole.at(t, n % 7 == 0), streamed.at(t, n % 7 == 0))) << GetParam() << " t " << t;
  }
  EXPECT_TRUE(sameState(whole.at(whole.duration()), streamed.at(streamed.duration())));
}

TEST_P(StreamedSimulation, StreamIsTheWholeStreamRecordForRecord) {
  const Simulator whole(scenario(GetParam()));
  // A 1 s window (plus ci_imu_gaps' longest lost IMU block, 1.5 s): the generator never asks the truth further
  // behind its newest record (ci_outage's 20 s outages included: a fix is placed when it is read).
  const Simulator streamed(scenario(GetParam()), {}, SimulatorStorage::kStreamed, 1.0);
  EXPECT_TRUE(streamed.data().imu.empty());  // nothing held: the records are made as the stream is read
  const std::unique_ptr<MeasurementStream> a = whole.stream();
  const std::unique_ptr<MeasurementStream> b = streamed.stream();
  size_t imu = 0, gnss = 0, odometer = 0;
  for (;;) {
    const std::optional<Measurement> x = a->next();
    const std::optional<Measurement> y = b->next();
    ASSERT_EQ(x.has_value(), y.has_value()) << "after " << imu << " IMU records";
    if (!x) break;
    ASSERT_EQ(x->index(), y->index()) << "after " << imu << " IMU records";
    if (const auto* i = std::get_if<ImuSample>(&*x)) {
      const auto& j = std::get<ImuSample>(*y);
      ASSERT_TRUE(i->t == j.t && sameBits(i->dt, j.dt) && sameVector(i->dtheta, j.dtheta) &&
                  sameVector(i->dvel, j.dvel) && i->odometer_speed.has_value() == j.odometer_speed.has_value() &&
                  (!i->odometer_speed || sameBits(*i->odometer_speed, *j.odometer_speed)))
          << "IMU record " << imu;
      ++imu;
    } else if (const auto* g = std::get_if<GnssFix>(&*x)) {
      const auto& k = std::get<GnssFix>(*y);
      ASSERT_TRUE(g->t == k.t && sameBits(g->position, k.position) && sameVector(g->std_ned, k.std_ned) &&
                  g->state == k.state)
          << "GNSS fix " << gnss;
      ++gnss;
    } else {
      const auto& o = std::get<OdometerSample>(*x);
      const auto& p = std::get<OdometerSample>(*y);
      ASSERT_TRUE(o.t == p.t && sameBits(o.speed, p.speed)) << "odometer sample " << odometer;
      ++odometer;
    }
  }
  EXPECT_EQ(imu, whole.data().imu.size());
  EXPECT_EQ(gnss, whole.data().gnss.size());
  EXPECT_EQ(odometer, whole.data().odometer.size());
  EXPECT_GT(gnss, 0u);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, StreamedSimulation, ::testing::Values("ci_imu_gaps", "ci_degraded", "ci_outage"));

// A generated world streams too: tests/simulator/streamed_world_test.cpp.

}  // namespace
}  // namespace gvins::sim
