#pragma once
/// The dataset folder of a simulation (DESIGN §4) written record by record (doc/memory.md, "Not flat yet" →
/// "gvins simulate and gvins scenario --out"): every record goes to its file's line as the generator makes it, so
/// that a simulation of hours holds none of them. writeDataset (simulator.h) feeds a whole simulation's vectors
/// through the same writer, so both give the same bytes.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/io/camera_file.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/simulator.h"

namespace gvins::sim {

/// Writes imu.txt, gnss.pos, odometer.txt, truth.nav, truth.txt, truth_imu_err.txt and gnss_truth.txt as the
/// records come (GeneratedRecordSink), sensors.yaml when the first IMU record comes, and manifest.yaml (its counts:
/// epochs, fixes, the clock's counts) in finish(). The truth is taken at the start and at the true instant of every
/// sample the IMU took, when the sample's error comes: a streamed truth answers there (inside its window).
/// gnss.pos and odometer.txt are written only when a record comes (as the whole writer writes no empty file).
/// A camera's frames come as CameraMeasurementStream renders them (CameraFrameSink): each one's PNG goes to cam0/
/// and its line to cam0.txt at once, so that frames are never held either.
class DatasetWriter final : public GeneratedRecordSink, public CameraFrameSink {
 public:
  /// Creates `dir` and opens the files. `progress` is told the fraction of the data's time written (p0 .. p1).
  DatasetWriter(const Simulator& sim, const std::string& dir, const ProgressCallback& progress = {}, double p0 = 0.0,
                double p1 = 1.0);
  ~DatasetWriter() override;
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  void imuRecord(const ImuSample& record) override;
  void imuSampleTaken(const ImuErrorTruth& error) override;
  void imuLogEnded(const ClockLogCounts& counts) override;
  void odometer(const OdometerSample& sample) override;
  void gnssEpoch(const GnssEpochTruth& epoch) override;
  void gnssFix(const GnssFix& fix) override;

  /// One rendered frame: its PNG (dir/cam0/imageFileName(t)) and its cam0.txt line; the manifest then has the
  /// camera sections.
  void cameraFrame(const render::CameraFrame& frame) override;
  /// Closes the files and writes manifest.yaml. Throws InputError when a file could not be written, and when the
  /// IMU log has not ended (the stream was not read to its end) or had no record.
  void finish();

  /// What has been written so far.
  struct Counts {
    size_t imu_records = 0, gnss_fixes = 0, frames = 0;
  };
  Counts counts() const { return {imu_records_, fixes_, frames_}; }
  /// Wall time spent in the writer's calls so far (s): formatting, the truth it asks for, PNG encoding, the
  /// writes. A run that writes its dataset as it goes (`gvins scenario --out`) reports its processing time
  /// without it, as a run on a whole simulation, which writes the dataset after the run, does.
  double busySeconds() const { return busy_seconds_; }

 private:
  class File;  // one text file written line by line
  void reportProgress(TimeNs t, const char* phase);
  const Simulator& sim_;
  std::string dir_;
  ProgressCallback progress_;
  double p0_, p1_;
  std::unique_ptr<File> imu_, gnss_, odometer_, truth_nav_, truth_tum_, truth_err_, gnss_truth_, camera_;
  bool imu_odometer_column_ = false, gnss_velocity_columns_ = false;
  size_t odometer_wheels_ = 0;
  TimeNs last_truth_t_ = 0;  ///< the previous truth record's time (the start first): truth_imu_err.txt's 10 Hz
  int reported_percent_ = -1;
  double busy_seconds_ = 0.0;
  std::optional<ClockLogCounts> imu_log_;
  size_t epochs_ = 0, fixes_ = 0, odometer_samples_ = 0, imu_records_ = 0, frames_ = 0;
};

/// Writes the dataset folder of a streamed simulator (SimulatorStorage::kStreamed), reading its stream to the end
/// (with a camera, a CameraMeasurementStream's: frames rendered and written one at a time): the same files as
/// writeDataset of the same scenario simulated whole, byte for byte. Returns what it wrote. Throws InputError as
/// DatasetWriter does.
DatasetWriter::Counts writeStreamedDataset(const Simulator& sim, const std::string& dir,
                                           const ProgressCallback& progress = {});

}  // namespace gvins::sim
