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

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gvins/common/io/camera_file.h"
#include "gvins/common/io/gnss_file.h"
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
  /// Keep the records of every file in memory (imu(), odometer(), gnss(), images()). False: the constructor still
  /// reads and validates every file whole (every error is raised there, and reports() is complete), but keeps
  /// only their summaries, and next() reads them again record by record: memory does not grow with the log
  /// (doc/memory.md; `gvins run` does this).
  bool keep_samples = true;
};

/// What the constructor learned about a record file (IMU, odometer, GNSS, camera), kept or not.
struct SampleFileSummary {
  std::size_t count = 0;            ///< records accepted (samples, epochs, frames)
  TimeNs first = 0;                 ///< time of the first record (when count > 0)
  TimeNs last = 0;                  ///< time of the last record
  bool any_odometer_speed = false;  ///< IMU: some sample carries imu.txt column 8
};

/// A dataset folder as a measurement stream. Loads everything at construction (88 bytes per IMU sample: 1.5 GB for
/// 24 h at 200 Hz; 128 bytes per GNSS epoch; about 115 bytes per frame of cam0.txt, its path included: 200 MB a day
/// at 20 Hz), and the vectors stay accessible for tools that need random access; or, with
/// DatasetReaderOptions::keep_samples false, validates every file at construction and streams them all from disk,
/// holding one record per file (doc/memory.md).
class DatasetReader : public MeasurementStream {
 public:
  /// Reads and validates the folder `dir`. Throws InputError.
  explicit DatasetReader(const std::string& dir, const DatasetReaderOptions& options = {});

  /// The next measurement in time order, nullopt at the end. Streaming, it throws InputError only if a file
  /// changed since the constructor read it.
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
  /// Count and time span of the accepted GNSS epochs of gnss.pos (count 0 if absent).
  const SampleFileSummary& gnssSummary() const { return gnss_summary_; }
  /// Count and time span of the frames of cam0.txt (count 0 if absent).
  const SampleFileSummary& imageSummary() const { return image_summary_; }
  /// All accepted GNSS epochs of gnss.pos (empty if the file is absent). Only with keep_samples (asserted).
  const std::vector<GnssFix>& gnss() const;
  /// All samples of odometer.txt (empty if absent; imu.txt column 8 stays in ImuSample::odometer_speed). Only with
  /// keep_samples (asserted).
  const std::vector<OdometerSample>& odometer() const;
  /// All frames of cam0.txt, paths into cam0/, no pixels (empty if absent). Only with keep_samples (asserted).
  const std::vector<ImageFrame>& images() const;
  /// Warnings per file name ("imu.txt", "gnss.pos", "odometer.txt", "cam0.txt"); files read without warnings
  /// have an empty report, absent files no entry.
  const std::map<std::string, ReadReport>& reports() const { return reports_; }
  /// All warnings of all files merged.
  ReadReport totalReport() const;
  /// Total number of measurements the stream yields.
  std::size_t size() const {
    return imu_summary_.count + gnss_summary_.count + odometer_summary_.count + image_summary_.count;
  }

 private:
  /// One file's place in the time merge: its kept records and a cursor (keep_samples), or its file reader and the
  /// next record, read ahead (streaming).
  template <class Record, class Reader>
  class Source {
   public:
    std::vector<Record> kept;
    /// Streams from `reader` from now on (until rewind).
    void stream(std::unique_ptr<Reader> reader) {
      reader_ = std::move(reader);
      head_ = reader_->next();
    }
    /// Time of the next record, nullopt at the end.
    std::optional<TimeNs> headTime() const {
      if (reader_) return head_ ? std::optional<TimeNs>(head_->t) : std::nullopt;
      return cursor_ < kept.size() ? std::optional<TimeNs>(kept[cursor_].t) : std::nullopt;
    }
    /// The next record (headTime() must be set), and on to the one after.
    Record take() {
      if (reader_) return *std::exchange(head_, reader_->next());
      return kept[cursor_++];
    }
    void rewind() {
      cursor_ = 0;
      reader_.reset();
      head_.reset();
    }

   private:
    std::size_t cursor_ = 0;
    std::unique_ptr<Reader> reader_;
    std::optional<Record> head_;
  };

  /// Opens the second read of every file (streaming, at the first next()).
  void openStreams();

  std::string dir_;
  SensorsConfig sensors_;
  std::map<std::string, ReadReport> reports_;
  bool keep_samples_ = true;
  SampleFileSummary imu_summary_, odometer_summary_, gnss_summary_, image_summary_;
  // Merge sources, in the order of Measurement's alternatives.
  Source<ImuSample, ImuFileReader> imu_;
  Source<GnssFix, GnssFileReader> gnss_;
  Source<OdometerSample, OdometerFileReader> odometer_;
  Source<ImageFrame, CameraFileReader> images_;
  // Streaming (keep_samples false): what the second read of each file needs (an empty path: no such file).
  std::string imu_path_, gnss_path_, odometer_path_, camera_path_;
  ImuFileFormat imu_format_ = ImuFileFormat::kText;
  ImuReadOptions imu_options_;
  CameraReadOptions camera_options_;
  bool streams_open_ = false;
};

}  // namespace gvins
