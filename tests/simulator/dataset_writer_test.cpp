// The dataset folder written record by record from a streamed simulation (writeStreamedDataset, DatasetWriter:
// doc/memory.md) against the folder writeDataset writes from the same scenario simulated whole: the same files, byte
// for byte, on scenarios with clock artefacts and lost IMU blocks, a separate odometer.txt (ci_imu_gaps), the
// odometer in imu.txt and GNSS fix states (ci_degraded), and GNSS outages (ci_outage). The streamed truth answers
// only 1 s behind the newest time asked, so a writer that asked it late would fail here. A camera's frames are
// rendered as the stream reaches them and written one by one: the same PNGs and cam0.txt (a short camera scenario).
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/simulator/dataset_writer.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "../common/file_contents.h"
#include "../common/scratch_dir.h"
#include "../scenario/require_gl.h"
#include "short_camera_scenario.h"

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

TEST(StreamedDataset, WritesACamerasFramesAsTheWholeSimulationDoes) {
  // The frames are rendered as the stream reaches them and written one at a time (DatasetWriter::cameraFrame): the
  // same PNGs, cam0.txt and manifest as the whole simulation's folder (which goes through the same writer).
  GVINS_REQUIRE_GL();
  YAML::Emitter e;
  e << test::shortCameraScenarioYaml();
  const Scenario sc = parseScenario(e.c_str(), "ci_camera_short.yaml", GVINS_SOURCE_DIR);
  const fs::path whole_dir = freshDir("camera_whole"), streamed_dir = freshDir("camera_streamed");
  const Simulator whole(sc);
  writeDataset(whole, whole_dir.string());
  const Simulator streamed(sc, {}, SimulatorStorage::kStreamed, 1.0);
  const DatasetWriter::Counts n = writeStreamedDataset(streamed, streamed_dir.string());
  EXPECT_EQ(n.imu_records, whole.data().imu.size());
  EXPECT_GT(n.frames, 40u);  // 2 Hz over the 27 s drive

  for (const char* sub : {"", "cam0"}) {
    const std::set<std::string> names = test::fileNamesIn(whole_dir / sub);
    ASSERT_EQ(names, test::fileNamesIn(streamed_dir / sub)) << sub;
    if (std::string(sub) == "cam0") {
      EXPECT_EQ(names.size(), n.frames);
    }
    for (const std::string& f : names) {
      if (fs::is_directory(whole_dir / sub / f)) continue;
      const std::string a = test::fileBytes(whole_dir / sub / f), b = test::fileBytes(streamed_dir / sub / f);
      EXPECT_FALSE(a.empty()) << sub << "/" << f;
      EXPECT_TRUE(a == b) << sub << "/" << f << " differs (" << a.size() << " and " << b.size() << " bytes)";
    }
  }
  EXPECT_EQ(test::fileNamesIn(whole_dir).count("cam0.txt"), 1u);
  fs::remove_all(whole_dir);
  fs::remove_all(streamed_dir);
}

}  // namespace
}  // namespace gvins::sim
