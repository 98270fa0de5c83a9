#include "gvins/common/io/dataset_reader.h"

#include <filesystem>
#include <limits>
#include <utility>

#include "gvins/common/error.h"
#include "gvins/common/io/camera_file.h"
#include "gvins/common/io/gnss_file.h"
#include "gvins/common/io/imu_file.h"
#include "gvins/common/io/odometer_file.h"

namespace gvins {

namespace fs = std::filesystem;

namespace {

void summarize(SampleFileSummary* s, TimeNs t) {
  if (s->count == 0) s->first = t;
  s->last = t;
  ++s->count;
}

}  // namespace

DatasetReader::DatasetReader(const std::string& dir, const DatasetReaderOptions& options)
    : dir_(dir), keep_samples_(options.keep_samples) {
  if (!fs::is_directory(dir)) throw InputError(dir, 0, "", "dataset folder not found");
  const fs::path root(dir);
  sensors_ = loadSensorsConfig((root / "sensors.yaml").string());
  const int week = sensors_.gps_week.value_or(0);

  const fs::path imu_text = root / "imu.txt";
  const fs::path imu_binary = root / "imu.bin";
  const bool text = fs::exists(imu_text);
  if (text && fs::exists(imu_binary)) {
    throw InputError(dir, 0, "", "both imu.txt and imu.bin are present; keep the one to use");
  }
  if (!text && !fs::exists(imu_binary)) throw InputError(imu_text.string(), 0, "", "required file not found (nor imu.bin)");
  imu_options_ = ImuReadOptions{week, sensors_.imu.rate_hz};
  imu_path_ = (text ? imu_text : imu_binary).string();
  imu_format_ = text ? ImuFileFormat::kText : ImuFileFormat::kBinary;
  {
    // The whole file is read here in either mode, so that every error of it is raised before a run starts.
    ImuFileReader reader(imu_path_, imu_format_, imu_options_);
    while (std::optional<ImuSample> s = reader.next()) {
      summarize(&imu_summary_, s->t);
      if (s->odometer_speed) imu_summary_.any_odometer_speed = true;
      if (keep_samples_) imu_.push_back(*s);
    }
    reports_[text ? "imu.txt" : "imu.bin"] = reader.report();
  }

  const fs::path gnss_path = root / "gnss.pos";
  if (fs::exists(gnss_path)) {
    ReadResult<GnssFix> r = readGnssFile(gnss_path.string(), TimeReadOptions{week});
    gnss_ = std::move(r.records);
    reports_["gnss.pos"] = std::move(r.report);
  } else if (options.require_gnss) {
    throw InputError(gnss_path.string(), 0, "", "required file not found");
  }

  const fs::path odo_path = root / "odometer.txt";
  if (fs::exists(odo_path)) {
    odometer_path_ = odo_path.string();
    OdometerFileReader reader(odometer_path_, TimeReadOptions{week});
    while (std::optional<OdometerSample> s = reader.next()) {
      summarize(&odometer_summary_, s->t);
      if (keep_samples_) odometer_.push_back(std::move(*s));
    }
    reports_["odometer.txt"] = reader.report();
  }

  const fs::path cam_path = root / "cam0.txt";
  if (fs::exists(cam_path)) {
    CameraReadOptions co;
    co.week = week;
    co.image_dir = (root / "cam0").string();
    co.check_files = options.check_image_files;
    ReadResult<ImageFrame> r = readCameraFile(cam_path.string(), co);
    images_ = std::move(r.records);
    reports_["cam0.txt"] = std::move(r.report);
  }
}

const std::vector<ImuSample>& DatasetReader::imu() const {
  GVINS_ASSERT(keep_samples_, "DatasetReader::imu() needs DatasetReaderOptions::keep_samples");
  return imu_;
}

const std::vector<OdometerSample>& DatasetReader::odometer() const {
  GVINS_ASSERT(keep_samples_, "DatasetReader::odometer() needs DatasetReaderOptions::keep_samples");
  return odometer_;
}

std::optional<Measurement> DatasetReader::next() {
  if (!keep_samples_ && !streams_open_) {
    // The second read of files validated in the constructor: it fails only if they changed in between.
    imu_reader_ = std::make_unique<ImuFileReader>(imu_path_, imu_format_, imu_options_);
    imu_head_ = imu_reader_->next();
    if (!odometer_path_.empty()) {
      odometer_reader_ = std::make_unique<OdometerFileReader>(odometer_path_, TimeReadOptions{imu_options_.week});
      odometer_head_ = odometer_reader_->next();
    }
    streams_open_ = true;
  }
  // Smallest (time, rank) among the heads of the four sources; sources are few, so a linear scan is enough.
  int best = -1;
  TimeNs best_t = std::numeric_limits<TimeNs>::max();
  int best_rank = std::numeric_limits<int>::max();
  auto consider = [&](int source, std::size_t size, TimeNs t, int rank) {
    if (cursor_[source] >= size) return;
    if (t < best_t || (t == best_t && rank < best_rank)) {
      best = source;
      best_t = t;
      best_rank = rank;
    }
  };
  // Ranks as measurementOrderRank: IMU 0, odometer 1, GNSS 2, image 3.
  if (keep_samples_) {
    if (cursor_[0] < imu_.size()) consider(0, imu_.size(), imu_[cursor_[0]].t, 0);
    if (cursor_[2] < odometer_.size()) consider(2, odometer_.size(), odometer_[cursor_[2]].t, 1);
  } else {
    if (imu_head_) consider(0, 1, imu_head_->t, 0);
    if (odometer_head_) consider(2, 1, odometer_head_->t, 1);
  }
  if (cursor_[1] < gnss_.size()) consider(1, gnss_.size(), gnss_[cursor_[1]].t, 2);
  if (cursor_[3] < images_.size()) consider(3, images_.size(), images_[cursor_[3]].t, 3);
  switch (best) {
    case 0:
      if (keep_samples_) return Measurement(imu_[cursor_[0]++]);
      return Measurement(*std::exchange(imu_head_, imu_reader_->next()));
    case 1: return Measurement(gnss_[cursor_[1]++]);
    case 2:
      if (keep_samples_) return Measurement(odometer_[cursor_[2]++]);
      return Measurement(*std::exchange(odometer_head_, odometer_reader_->next()));
    case 3: return Measurement(images_[cursor_[3]++]);
    default: return std::nullopt;
  }
}

void DatasetReader::rewind() {
  cursor_.fill(0);
  imu_reader_.reset();
  odometer_reader_.reset();
  imu_head_.reset();
  odometer_head_.reset();
  streams_open_ = false;
}

ReadReport DatasetReader::totalReport() const {
  ReadReport total;
  for (const auto& [file, report] : reports_) total.merge(report);
  return total;
}

}  // namespace gvins
