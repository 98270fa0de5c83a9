#pragma once
// One simulated ci_gins run (scenario seed), shared by the tests of this binary that need a realistic GNSS/INS
// dataset: simulated once on first use.
#include <filesystem>
#include <memory>
#include <string>

#include "../common/scratch_dir.h"
#include "gvins/common/io/dataset_writer.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"

namespace gvins::test {

struct CiGinsSimulation {
  sim::Scenario scenario;
  std::unique_ptr<sim::Simulator> sim;
};

inline const CiGinsSimulation& ciGinsSimulation() {
  static const CiGinsSimulation s = [] {
    CiGinsSimulation x;
    x.scenario = sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml", GVINS_SOURCE_DIR);
    x.sim = std::make_unique<sim::Simulator>(x.scenario);
    return x;
  }();
  return s;
}

/// The first `seconds` of the ci_gins simulation as a dataset folder (scratch folder "outputs_<name>"); GNSS stamps
/// shifted by `gnss_shift_s`.
inline std::string writeCiGinsDataset(const std::string& name, double seconds, double gnss_shift_s = 0.0) {
  const sim::Scenario& sc = ciGinsSimulation().scenario;
  const sim::SimulatedData& data = ciGinsSimulation().sim->data();
  const TimeNs end = sc.start_time + secondsToNs(seconds);
  DatasetContents d;
  d.sensors = sim::sensorsConfigOf(sc);  // what the simulator's sensors.yaml says
  for (const ImuSample& s : data.imu)
    if (s.t <= end) d.imu.push_back(s);
  for (GnssFix f : data.gnss) {
    if (f.t > end) continue;
    f.t += secondsToNs(gnss_shift_s);
    d.gnss.push_back(f);
  }
  for (const OdometerSample& o : data.odometer)
    if (o.t <= end) d.odometer.push_back(o);
  const std::string dir = scratchPath("outputs_" + name);
  std::filesystem::remove_all(dir);
  writeDataset(dir, d);
  return dir;
}

}  // namespace gvins::test
