#pragma once
/// The simulator: a scenario in, ground truth and all (non-camera) sensor data out, in memory. An in-process
/// MeasurementStream over the data (no disk), and a writer of the dataset folder of DESIGN §4.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gvins/common/io/sensors_config.h"
#include "gvins/common/measurement_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/sensor_models.h"
#include "gvins/simulator/truth_trajectory.h"

namespace gvins::sim {

/// Everything the simulator generates (time-ordered within each vector).
struct SimulatedData {
  /// The IMU log as imu.txt holds it (the in-process stream yields the same records): increments at the IMU rate,
  /// FRD, noise as the truth profile says, stamps and records as `sensors.imu.clock` says (clock_artifacts.h).
  /// `dt` is the stamp difference to the previous record (the nominal period for the first and on the clean grid),
  /// as a reader of imu.txt computes it; a duplicated record is an exact copy.
  std::vector<ImuSample> imu;
  /// True end instant (GPS time) of the interval each `imu` record integrated (equal to its stamp on a clean log).
  std::vector<TimeNs> imu_true_time;
  ClockLogCounts imu_log;                ///< what the clock artefacts did to the IMU log
  /// Valid fixes (state none omitted); positions at the resolution of gnss.pos (gnssPositionAsStored), as a
  /// receiver log has them, so that the written dataset holds the same numbers.
  std::vector<GnssFix> gnss;
  std::vector<OdometerSample> odometer;  ///< empty when the odometer rides in ImuSample::odometer_speed
  /// True IMU errors, one per sample the sensor took (dropped and lost ones included), stamped at its true instant.
  std::vector<ImuErrorTruth> imu_error;
  std::vector<GnssEpochTruth> gnss_truth;  ///< one per epoch, including outages
};

/// What a dataset of the scenario says about its sensors (the sensors.yaml writeDataset writes, without the camera
/// section): IMU rate and the ASSUMED IMU noise, GPS week, the w-frame origin, the GNSS antenna lever arm (when
/// GNSS is enabled) and the odometer mounting (when the odometer is enabled). Values exactly as the scenario gives
/// them; Simulator::sensors() is the same configuration as the written file stores it.
SensorsConfig sensorsConfigOf(const Scenario& scenario);

/// Progress report: fraction done in [0, 1] and a phase name.
using ProgressCallback = std::function<void(double fraction, const char* phase)>;

/// What a Simulator holds (doc/memory.md, "Studies of long logs").
enum class SimulatorStorage {
  /// The whole truth and every record (SimulatedData): for writeDataset, the camera, tests. About 60 kB per second
  /// of data at 200 Hz (5 GB a day).
  kWhole,
  /// Nothing but the scenario: the truth is integrated in a moving window (TruthStorage::kStreamed) and stream()
  /// generates the records as they are read, the same records as kWhole's, bit for bit. data() is empty and the
  /// truth answers only within kStreamedWindowS behind the latest time asked; one stream() per simulator. Memory
  /// does not grow with the data; a generated world's canopy windows and ground are made from truths of their own,
  /// walked forward (world::canopyWindows, world::routeGroundOf). A camera renders from it as the stream reaches
  /// each frame (CameraMeasurementStream); writeDataset needs kWhole.
  kStreamed,
};

/// Whether the scenario has a camera section (sensors.camera, not null).
bool scenarioHasCamera(const Scenario& sc);

/// Sees the records of a streamed simulation as its generator makes them (Simulator::stream(sink)): what a
/// dataset writer needs beyond the measurement stream (the true errors, the epochs without a fix, the clock's
/// counts). Each kind comes in time order; the kinds interleave as the merged stream reads ahead (one record of
/// each sensor), so the truth asked at a record's time is inside the streamed truth's window.
class GeneratedRecordSink {
 public:
  virtual ~GeneratedRecordSink() = default;
  /// One record of the IMU log (imu.txt's), after the true errors of the samples taken up to it.
  virtual void imuRecord(const ImuSample& record) = 0;
  /// The true error of one sample the sensor took (dropped and lost ones included), stamped at its true instant.
  virtual void imuSampleTaken(const ImuErrorTruth& error) = 0;
  /// The IMU log has ended: what the clock artefacts did to it.
  virtual void imuLogEnded(const ClockLogCounts& counts) = 0;
  virtual void odometer(const OdometerSample& sample) = 0;
  /// Every GNSS epoch (outages included), and then, for one with a fix, its fix.
  virtual void gnssEpoch(const GnssEpochTruth& epoch) = 0;
  virtual void gnssFix(const GnssFix& fix) = 0;
};

class Simulator {
 public:
  /// Runs the scenario (truth, IMU, GNSS, odometer): whole (all of it now), or streamed (as stream() is read).
  /// Throws InputError for undrivable routes.
  /// `streamed_window_s`: how far back a streamed truth answers (TruthTrajectory's window), plus the longest lost
  /// block of the IMU log (made through before the odometer asks the truth inside it).
  explicit Simulator(Scenario scenario, const ProgressCallback& progress = {},
                     SimulatorStorage storage = SimulatorStorage::kWhole, double streamed_window_s = kStreamedWindowS);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const TruthTrajectory& truth() const { return *truth_; }
  const SimulatedData& data() const { return data_; }
  /// The dataset's sensors.yaml as a reader of the written dataset gets it (sensorsConfigOf(scenario()) through
  /// the file's text), so that an in-process run and a run on the written dataset are configured alike.
  const SensorsConfig& sensors() const { return sensors_; }

  /// A stream over the generated data in DESIGN §2 order (IMU, odometer, GNSS at equal times). The stream
  /// refers to this simulator, which must outlive it. It carries no camera frames (CameraMeasurementStream in
  /// camera_stream.h adds rendered frames in-process; writeDataset renders them to disk).
  std::unique_ptr<MeasurementStream> stream() const;
  /// The same stream of a streamed simulator, which also hands every generated record to `sink` (which must
  /// outlive it) as it is made; read it to its end for the sink to see every record.
  std::unique_ptr<MeasurementStream> stream(GeneratedRecordSink* sink) const;

  SimulatorStorage storage() const { return storage_; }

 private:
  class Generator;        // the one generator of the records (simulator.cpp)
  class GeneratedStream;  // stream() of a streamed simulator
  Scenario scenario_;
  SimulatorStorage storage_ = SimulatorStorage::kWhole;
  std::unique_ptr<TruthTrajectory> truth_;
  SimulatedData data_;
  SensorsConfig sensors_;
};

/// Writes the dataset folder (DESIGN §4): imu.txt, gnss.pos, odometer.txt (unless in imu.txt), sensors.yaml,
/// truth.nav, truth.txt (truth at the start and every IMU time), truth_imu_err.txt (10 Hz), gnss_truth.txt and
/// manifest.yaml. With a camera (Scenario::camera and Scenario::scene), also renders every frame into cam0/
/// (PNG, named imageFileName(t)) with cam0.txt and the camera section of sensors.yaml (the true calibration);
/// scene frame = w shifted down by vehicle.imu_height (doc/scenario_schema.md). Creates `dir`. Throws InputError
/// on I/O failure, a bad camera section, a missing scene or no GL context.
void writeDataset(const Simulator& sim, const std::string& dir, const ProgressCallback& progress = {});

}  // namespace gvins::sim
