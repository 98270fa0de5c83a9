#include "gvins/common/io/dataset_reader.h"

#include <filesystem>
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

  // Every file is read whole here in either mode, so that every error of it is raised, and every warning is in
  // reports(), before a run starts; streaming keeps only the summaries and reads the files again in next().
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
    ImuFileReader reader(imu_path_, imu_format_, imu_options_);
    while (std::optional<ImuSample> s = reader.next()) {
      summarize(&imu_summary_, s->t);
      if (s->odometer_speed) imu_summary_.any_odometer_speed = true;
      if (keep_samples_) imu_.kept.push_back(*s);
    }
    reports_[text ? "imu.txt" : "imu.bin"] = reader.report();
  }

  const fs::path gnss_path = root / "gnss.pos";
  if (fs::exists(gnss_path)) {
    gnss_path_ = gnss_path.string();
    GnssFileReader reader(gnss_path_, TimeReadOptions{week});
    while (std::optional<GnssFix> f = reader.next()) {
      summarize(&gnss_summary_, f->t);
      if (keep_samples_) gnss_.kept.push_back(*f);
    }
    reports_["gnss.pos"] = reader.report();
  } else if (options.require_gnss) {
    throw InputError(gnss_path.string(), 0, "", "required file not found");
  }

  const fs::path odo_path = root / "odometer.txt";
  if (fs::exists(odo_path)) {
    odometer_path_ = odo_path.string();
    OdometerFileReader reader(odometer_path_, TimeReadOptions{week});
    while (std::optional<OdometerSample> s = reader.next()) {
      summarize(&odometer_summary_, s->t);
      if (keep_samples_) odometer_.kept.push_back(std::move(*s));
    }
    reports_["odometer.txt"] = reader.report();
  }

  const fs::path cam_path = root / "cam0.txt";
  if (fs::exists(cam_path)) {
    camera_path_ = cam_path.string();
    camera_options_.week = week;
    camera_options_.image_dir = (root / "cam0").string();
    camera_options_.check_files = options.check_image_files;
    CameraFileReader reader(camera_path_, camera_options_);
    while (std::optional<ImageFrame> f = reader.next()) {
      summarize(&image_summary_, f->t);
      if (keep_samples_) images_.kept.push_back(std::move(*f));
    }
    reports_["cam0.txt"] = reader.report();
    // The image files were checked just now, as the kept frames are; the second read does not look at them again
    // (a file that vanishes during the run is the consumer's unreadable frame, kept frames or not).
    camera_options_.check_files = false;
  }
}

const std::vector<ImuSample>& DatasetReader::imu() const {
  GVINS_ASSERT(keep_samples_, "DatasetReader::imu() needs DatasetReaderOptions::keep_samples");
  return imu_.kept;
}

const std::vector<GnssFix>& DatasetReader::gnss() const {
  GVINS_ASSERT(keep_samples_, "DatasetReader::gnss() needs DatasetReaderOptions::keep_samples");
  return gnss_.kept;
}

const std::vector<OdometerSample>& DatasetReader::odometer() const {
  GVINS_ASSERT(keep_samples_, "DatasetReader::odometer() needs DatasetReaderOptions::keep_samples");
  return odometer_.kept;
}

const std::vector<ImageFrame>& DatasetReader::images() const {
  GVINS_ASSERT(keep_samples_, "DatasetReader::images() needs DatasetReaderOptions::keep_samples");
  return images_.kept;
}

void DatasetReader::openStreams() {
  // The second read of files validated in the constructor, with the same options (but the image check): it
  // yields the same records, and fails only if a file changed in between.
  const TimeReadOptions time_options{imu_options_.week};
  imu_.stream(std::make_unique<ImuFileReader>(imu_path_, imu_format_, imu_options_));
  if (!gnss_path_.empty()) gnss_.stream(std::make_unique<GnssFileReader>(gnss_path_, time_options));
  if (!odometer_path_.empty()) odometer_.stream(std::make_unique<OdometerFileReader>(odometer_path_, time_options));
  if (!camera_path_.empty()) images_.stream(std::make_unique<CameraFileReader>(camera_path_, camera_options_));
  streams_open_ = true;
}

std::optional<Measurement> DatasetReader::next() {
  if (!keep_samples_ && !streams_open_) openStreams();
  // The source whose next record has the smallest (time, rank); sources are few, so a linear scan is enough.
  // Sources in the order of Measurement's alternatives, ranks as measurementOrderRank: IMU 0, odometer 1, GNSS 2,
  // image 3.
  const std::optional<TimeNs> heads[] = {imu_.headTime(), gnss_.headTime(), odometer_.headTime(), images_.headTime()};
  constexpr int kRank[] = {0, 2, 1, 3};
  int best = -1;
  for (int source = 0; source < 4; ++source) {
    if (!heads[source]) continue;
    if (best < 0 || *heads[source] < *heads[best] || (*heads[source] == *heads[best] && kRank[source] < kRank[best])) {
      best = source;
    }
  }
  switch (best) {
    case 0: return Measurement(imu_.take());
    case 1: return Measurement(gnss_.take());
    case 2: return Measurement(odometer_.take());
    case 3: return Measurement(images_.take());
    default: return std::nullopt;
  }
}

void DatasetReader::rewind() {
  imu_.rewind();
  gnss_.rewind();
  odometer_.rewind();
  images_.rewind();
  streams_open_ = false;
}

ReadReport DatasetReader::totalReport() const {
  ReadReport total;
  for (const auto& [file, report] : reports_) total.merge(report);
  return total;
}

}  // namespace gvins
