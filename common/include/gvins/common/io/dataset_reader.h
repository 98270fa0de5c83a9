#pragma once
/// Reading a dataset folder (DESIGN §4) as a MeasurementStream.
///
/// Files: sensors.yaml (required), imu.txt or imu.bin (the i2Nav binary IMU format; exactly one of the two is
/// required, with at least one sample), gnss.pos, odometer.txt, cam0.txt
/// (each optional; absent means "no such sensor"). All files are read and validated in the constructor
/// (errors throw InputError naming file:line: field), then next() yields their records merged in time order,
/// equal times ordered by measurementOrderRank (IMU, odometer, GNSS, image). SOW is unwrapped from
/// sensors.yaml's gps_week (0 if absent); the IMU's first dt and gap threshold come from imu.rate_hz.
/// Images are not decoded: ImageFrame::path points into cam0/, ImageFrame::image is empty; loading the PNG
/// (8-bit grayscale) is the consumer's job, since gvins_common carries no image library.
/// Ground truth (truth.nav, truth.txt, truth_imu_err.txt) is not part of the stream: read it with
/// readNavFile / readImuErrorFile / the TUM reader.

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/io/imu_file.h"
#include "gvins/common/io/odometer_file.h"
#include "gvins/common/io/read_report.h"
#include "gvins/common/io/sensors_config.h"
#include "gvins/common/measurement_stream.h"

namespace gvins {

/// Options of DatasetReader.
struct DatasetReaderOptions {
  bool require_gnss = false;        ///< throw InputError if gnss.pos is absent
  bool check_image_files = false;   ///< throw InputError if an image listed in cam0.txt does not exist
  /// Keep the IMU and odometer samples in memory (imu(), odometer()). False: the constructor still reads and
  /// validates both files whole (every error is raised there), but keeps only their summaries, and next() reads
  /// them again sample by sample: memory does not grow with the log (doc/memory.md; `gvins run` does this).
  bool keep_samples = true;
};

/// What the constructor learned about a sample file (IMU or odometer), kept or not.
struct SampleFileSummary {
  std::size_t count = 0;            ///< samples accepted
  TimeNs first = 0;                 ///< time of the first sample (when count > 0)
  TimeNs last = 0;                  ///< time of the last sample
  bool any_odometer_speed = false;  ///< IMU: some sample carries imu.txt column 8
};

/// A dataset folder as a measurement stream. Loads everything at construction (88 bytes per IMU sample: 1.5 GB for
/// 24 h at 200 Hz), and the vectors stay accessible for tools that need random access; or, with
/// DatasetReaderOptions::keep_samples false, validates the IMU and odometer files at construction and streams
/// them from disk (GNSS epochs and the frame list, at most a few MB a day, are kept either way).
class DatasetReader : public MeasurementStream {
 public:
  /// Reads and validates the folder `dir`. Throws InputError.
  explicit DatasetReader(const std::string& dir, const DatasetReaderOptions& options = {});

  /// The next measurement in time order, nullopt at the end.
  std::optional<Measurement> next() override;
  /// Starts the stream again from the first measurement.
  void rewind();

  /// The dataset folder as given.
  const std::string& directory() const { return dir_; }
  /// The loaded and validated sensors.yaml.
  const SensorsConfig& sensors() const { return sensors_; }
  /// All IMU samples of imu.txt (or imu.bin), in time order (never empty). Only with keep_samples (asserted).
  const std::vector<ImuSample>& imu() const;
  /// Count and time span of the IMU samples (kept or not).
  const SampleFileSummary& imuSummary() const { return imu_summary_; }
  /// Count and time span of the odometer.txt samples (count 0 if absent).
  const SampleFileSummary& odometerSummary() const { return odometer_summary_; }
  /// All accepted GNSS epochs of gnss.pos (empty if the file is absent).
  const std::vector<GnssFix>& gnss() const { return gnss_; }
  /// All samples of odometer.txt (empty if absent; imu.txt column 8 stays in ImuSample::odometer_speed). Only with
  /// keep_samples (asserted).
  const std::vector<OdometerSample>& odometer() const;
  /// All frames of cam0.txt, paths into cam0/, no pixels (empty if absent).
  const std::vector<ImageFrame>& images() const { return images_; }
  /// Warnings per file name ("imu.txt", "gnss.pos", "odometer.txt", "cam0.txt"); files read without warnings
  /// have an empty report, absent files no entry.
  const std::map<std::string, ReadReport>& reports() const { return reports_; }
  /// All warnings of all files merged.
  ReadReport totalReport() const;
  /// Total number of measurements the stream yields.
  std::size_t size() const {
    return imu_summary_.count + gnss_.size() + odometer_summary_.count + images_.size();
  }

 private:
  std::string dir_;
  SensorsConfig sensors_;
  std::vector<ImuSample> imu_;
  std::vector<GnssFix> gnss_;
  std::vector<OdometerSample> odometer_;
  std::vector<ImageFrame> images_;
  std::map<std::string, ReadReport> reports_;
  std::array<std::size_t, 4> cursor_{};  ///< next index per source: IMU, GNSS, odometer, image (variant order)
  bool keep_samples_ = true;
  SampleFileSummary imu_summary_, odometer_summary_;
  // Streaming (keep_samples false): the files, their readers (opened at the first next()) and each one's next
  // sample, read ahead for the time merge.
  std::string imu_path_, odometer_path_;
  ImuFileFormat imu_format_ = ImuFileFormat::kText;
  ImuReadOptions imu_options_;
  std::unique_ptr<ImuFileReader> imu_reader_;
  std::unique_ptr<OdometerFileReader> odometer_reader_;
  std::optional<ImuSample> imu_head_;
  std::optional<OdometerSample> odometer_head_;
  bool streams_open_ = false;
};

}  // namespace gvins
