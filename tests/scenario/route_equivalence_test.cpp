// The two routes from a scenario to an estimate give bit-identical results: in-process (the simulator's stream
// and Simulator::sensors()) and through the disk (writeDataset, DatasetReader, the sensors.yaml read back), both
// configured by runConfigForDataset. Every shipped GNSS/INS CI scenario (scenarios/ci_*.yaml without a camera),
// its first kSeconds of data (past the window's first marginalizations and, for ci_outage, an outage).
//
// By hand, every shipped GNSS/INS scenario at full length (minutes each):
//   GVINS_ROUTE_FULL_LENGTH=1 build/release/tests/gvins_gins_scenario_tests --gtest_filter='*RouteEquivalence.*'
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gvins/common/io/dataset_reader.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/run_config.h"
#include "../common/scratch_dir.h"

namespace gvins {
namespace {

constexpr double kSeconds = 70.0;  // s of data per CI scenario (20 s static start included)

bool fullLength() { return std::getenv("GVINS_ROUTE_FULL_LENGTH") != nullptr; }

/// The GNSS/INS scenarios: shipped scenario files with GNSS and without a camera (ci_* only, unless full length).
std::vector<std::string> ginsScenarios(bool ci_only) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(GVINS_SOURCE_DIR) + "/scenarios")) {
    const std::string name = e.path().stem().string();
    if (e.path().extension() != ".yaml" || (ci_only && name.rfind("ci_", 0) != 0)) continue;
    const sim::Scenario sc = sim::loadScenario(e.path().string(), GVINS_SOURCE_DIR);
    if ((sc.camera.IsDefined() && !sc.camera.IsNull()) || !sc.gnss.enabled) continue;  // not GNSS/INS
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The measurements of `inner` up to (and including) `end`.
class FirstPart final : public MeasurementStream {
 public:
  FirstPart(MeasurementStream& inner, TimeNs end) : inner_(inner), end_(end) {}
  std::optional<Measurement> next() override {
    std::optional<Measurement> m = inner_.next();
    if (!m || measurementTime(*m) > end_) return std::nullopt;
    return m;
  }

 private:
  MeasurementStream& inner_;
  TimeNs end_;
};

class RouteEquivalence : public ::testing::TestWithParam<std::string> {};

TEST_P(RouteEquivalence, InProcessAndThroughTheDiskGiveBitIdenticalTrajectories) {
  const std::string name = GetParam();
  const sim::Scenario sc =
      sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/" + name + ".yaml", GVINS_SOURCE_DIR);
  const sim::Simulator simulator(sc);
  const TimeNs end = fullLength() ? simulator.truth().endTime() : sc.start_time + secondsToNs(kSeconds);

  // In-process.
  const tools::RunConfig config_mem = tools::runConfigForDataset(simulator.sensors());
  const std::unique_ptr<MeasurementStream> stream = simulator.stream();
  FirstPart mem(*stream, end);
  const tools::GinsRunResult a = tools::runGins(mem, config_mem.estimator);

  // Through the disk.
  const std::string dir = test::scratchPath("route_" + name);
  std::filesystem::remove_all(dir);
  sim::writeDataset(simulator, dir);
  // As `gvins run` reads it: every file streamed, configured by the reader's checks.
  DatasetReaderOptions streamed;
  streamed.keep_samples = false;
  DatasetReader reader(dir, streamed);
  const tools::RunConfig config_disk = tools::runConfigForDataset(reader, std::nullopt);
  FirstPart disk(reader, end);
  const tools::GinsRunResult b = tools::runGins(disk, config_disk.estimator);
  std::filesystem::remove_all(dir);

  // The data decide which sensors are used, by both routes alike.
  EXPECT_EQ(config_mem.estimator.odometer_enabled, sc.odometer.enabled);
  EXPECT_EQ(config_mem.estimator.gnss_enabled, sc.gnss.enabled);
  EXPECT_EQ(tools::runConfigToYaml(config_mem), tools::runConfigToYaml(config_disk));
  EXPECT_EQ(a.status, GinsStatus::kRunning);
  EXPECT_EQ(a.counters.gnss_used, b.counters.gnss_used);
  EXPECT_EQ(a.counters.odometer_received, b.counters.odometer_received);
  EXPECT_EQ(a.counters.optimizations, b.counters.optimizations);
  ASSERT_GT(a.trajectory.size(), 500u);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  size_t identical = 0;
  for (size_t i = 0; i < a.trajectory.size(); ++i) {
    const StampedPose& p = a.trajectory[i];
    const StampedPose& q = b.trajectory[i];
    ASSERT_EQ(p.t, q.t) << i;
    // Bitwise: memcmp, so that even -0.0 against 0.0 would count as a difference.
    ASSERT_EQ(std::memcmp(p.p.data(), q.p.data(), sizeof(double) * 3), 0) << name << " pose " << i;
    ASSERT_EQ(std::memcmp(p.q.coeffs().data(), q.q.coeffs().data(), sizeof(double) * 4), 0) << name << " pose " << i;
    ++identical;
  }
  std::printf("%s: %zu poses over %.1f s bit-identical in-process and through the disk (odometer %s, %d GNSS fixes)\n",
              name.c_str(), identical, a.data_seconds, config_mem.estimator.odometer_enabled ? "on" : "off",
              a.counters.gnss_used);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, RouteEquivalence, ::testing::ValuesIn(ginsScenarios(!fullLength())),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(RouteEquivalenceCoverage, EveryShippedCiGinsScenarioIsCovered) {
  // The four GNSS/INS CI scenarios shipped today; a new one joins the list above by itself.
  const std::vector<std::string> ci = ginsScenarios(true);
  EXPECT_GE(ci.size(), 4u);
  for (const char* n : {"ci_gins", "ci_outage", "ci_degraded", "ci_bumps"})
    EXPECT_NE(std::find(ci.begin(), ci.end(), n), ci.end()) << n;
}

}  // namespace
}  // namespace gvins
