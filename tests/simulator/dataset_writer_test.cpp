// The dataset folder written record by record from a streamed simulation (writeStreamedDataset, DatasetWriter:
// doc/memory.md) against the folder writeDataset writes from the same scenario simulated whole: the same files, byte
// for byte, on scenarios with clock artefacts and lost IMU blocks, a separate odometer.txt (ci_imu_gaps), the
// odometer in imu.txt and GNSS fix states (ci_degraded), and GNSS outages (ci_outage). The streamed truth answers
// only 1 s behind the newest time asked, so a writer that asked it late would fail here.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/simulator/dataset_writer.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "../common/file_contents.h"
#include "../common/scratch_dir.h"

namespace gvins::sim {
namespace {

namespace fs = std::filesystem;

Scenario scenario(const std::string& name) {
  return loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/" + name + ".yaml", GVINS_SOURCE_DIR);
}

fs::path freshDir(const std::string& name) { return test::clearedScratchPath("dataset_writer_" + name); }

class StreamedDataset : public ::testing::TestWithParam<const char*> {};

TEST_P(StreamedDataset, IsTheWholeSimulationsFolderFileForFile) {
  const std::string name = GetParam();
  const fs::path whole_dir = freshDir(name + "_whole"), streamed_dir = freshDir(name + "_streamed");
  const Simulator whole(scenario(name));
  writeDataset(whole, whole_dir.string());
  const Simulator streamed(scenario(name), {}, SimulatorStorage::kStreamed, 1.0);
  const DatasetWriter::Counts n = writeStreamedDataset(streamed, streamed_dir.string());
  EXPECT_EQ(n.imu_records, whole.data().imu.size());
  EXPECT_EQ(n.gnss_fixes, whole.data().gnss.size());

  const std::set<std::string> names = test::fileNamesIn(whole_dir);
  ASSERT_EQ(names, test::fileNamesIn(streamed_dir));
  for (const char* expected : {"imu.txt", "gnss.pos", "gnss_truth.txt", "sensors.yaml", "truth.nav", "truth.txt",
                               "truth_imu_err.txt", "manifest.yaml"}) {
    EXPECT_EQ(names.count(expected), 1u) << name << ": " << expected;
  }
  for (const std::string& f : names) {
    const std::string a = test::fileBytes(whole_dir / f), b = test::fileBytes(streamed_dir / f);
    EXPECT_FALSE(a.empty()) << name << ": " << f;
    EXPECT_TRUE(a == b) << name << ": " << f << " differs (" << a.size() << " and " << b.size() << " bytes)";
  }
  fs::remove_all(whole_dir);
  fs::remove_all(streamed_dir);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, StreamedDataset, ::testing::Values("ci_imu_gaps", "ci_degraded", "ci_outage"));

TEST(StreamedDataset, ReadsWhatTheWholeStreamReads) {
  // The sink sees the records without changing them: the stream of a simulator with a writer attached yields what
  // the same simulator's plain stream yields (counted here; the bits: streamed_simulation_test.cpp).
  const fs::path dir = freshDir("sink");
  const Simulator whole(scenario("ci_imu_gaps"));
  const Simulator streamed(scenario("ci_imu_gaps"), {}, SimulatorStorage::kStreamed, 1.0);
  DatasetWriter writer(streamed, dir.string());
  const std::unique_ptr<MeasurementStream> s = streamed.stream(&writer);
  size_t imu = 0, gnss = 0, odometer = 0;
  while (const std::optional<Measurement> m = s->next()) {
    if (std::holds_alternative<ImuSample>(*m)) ++imu;
    if (std::holds_alternative<GnssFix>(*m)) ++gnss;
    if (std::holds_alternative<OdometerSample>(*m)) ++odometer;
  }
  writer.finish();
  EXPECT_EQ(imu, whole.data().imu.size());
  EXPECT_EQ(gnss, whole.data().gnss.size());
  EXPECT_EQ(odometer, whole.data().odometer.size());
  EXPECT_EQ(writer.counts().imu_records, imu);
  fs::remove_all(dir);
}

TEST(StreamedDataset, RefusesACamera) {
  // The frames are rendered from the whole truth (writeDataset); a streamed writer has none to write.
  const Simulator streamed(scenario("ci_camera"), {}, SimulatorStorage::kStreamed);
  const fs::path dir = freshDir("camera");
  EXPECT_THROW(writeStreamedDataset(streamed, dir.string()), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gvins::sim
