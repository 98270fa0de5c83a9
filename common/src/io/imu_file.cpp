#include "gvins/common/io/imu_file.h"

#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "gvins/common/error.h"
#include "text_table.h"

namespace gvins {

using io_detail::TextTableReader;

namespace {

void checkOptions(const std::string& path, const ImuReadOptions& options) {
  io_detail::checkWeekOption(path, options.week);
  if (!(options.nominal_rate_hz > 0.0) || !std::isfinite(options.nominal_rate_hz)) {
    throw InputError(path, 0, "nominal_rate_hz", "must be > 0, got " + std::to_string(options.nominal_rate_hz));
  }
}

}  // namespace

/// The text and the binary record readers, and what they share once a record is parsed: time, order, dt and the
/// gap warning.
struct ImuFileReader::Impl {
  Impl(const std::string& p, ImuFileFormat f, const ImuReadOptions& options)
      : path(p), format(f), nominal_dt(1.0 / options.nominal_rate_hz), unwrapper(options.week) {}

  /// The next record's values (SOW, dθ xyz, dv xyz [, speed [, second wheel speed]]) into `v` and its stamp as
  /// written into `stamp`; false at the end of the file.
  bool readRecord() {
    if (format == ImuFileFormat::kText) {
      if (!text->next()) return false;
      text->requireColumns({7, 8, 9}, "7, 8 or 9");
      v.resize(text->columns());
      v[0] = text->sow();
      for (std::size_t i = 1; i < v.size(); ++i) v[i] = text->number(i, kTextNames[i]);
      line = text->line();
      stamp.assign(text->field(0));
      return true;
    }
    constexpr std::size_t kRecordBytes = 7 * sizeof(double);
    unsigned char bytes[kRecordBytes];
    binary.read(reinterpret_cast<char*>(bytes), kRecordBytes);
    const std::size_t got = static_cast<std::size_t>(binary.gcount());
    if (got == 0) {
      if (binary.bad()) throw InputError(path, line, "", "read error");
      return false;
    }
    ++line;
    if (got != kRecordBytes) {
      throw InputError(path, line, "",
                       "truncated record: " + std::to_string(got) + " of " + std::to_string(kRecordBytes) +
                           " bytes (records are 7 little-endian doubles; record numbers count from 1)");
    }
    v.resize(7);
    for (std::size_t i = 0; i < 7; ++i) {
      uint64_t bits = 0;
      for (std::size_t k = 0; k < 8; ++k) bits |= static_cast<uint64_t>(bytes[8 * i + k]) << (8 * k);
      std::memcpy(&v[i], &bits, sizeof(double));
      if (!std::isfinite(v[i])) throw InputError(path, line, kTextNames[i], "must be finite");
    }
    if (v[0] < 0.0 || v[0] >= static_cast<double>(kSecondsPerWeek)) {
      throw InputError(path, line, "sow", "seconds of week out of range [0, 604800), got " + std::to_string(v[0]));
    }
    stamp = std::to_string(v[0]);
    return true;
  }

  /// The sample of the record just read, or nullopt for an exact duplicate (warning recorded).
  std::optional<ImuSample> assemble() {
    const TimeNs t = unwrapper.toTime(v[0]);
    if (!order.accept(path, line, stamp, t, v, "", report)) return std::nullopt;
    ImuSample s;
    s.t = t;
    s.dtheta = Eigen::Vector3d(v[1], v[2], v[3]);
    s.dvel = Eigen::Vector3d(v[4], v[5], v[6]);
    // The 9-column OB_GINS layout carries two wheel speeds; OB_GINS uses the first as the forward speed and
    // ignores the second, and so do we.
    if (v.size() >= 8) s.odometer_speed = v[7];
    if (samples == 0) {
      s.dt = nominal_dt;
    } else {
      s.dt = nsToSeconds(t - last_t);
      if (s.dt > 1.5 * nominal_dt) {
        report.warn(read_warning::kImuGap,
                    InputError(path, line, "sow", "gap of " + std::to_string(s.dt) + " s (nominal " +
                                                      std::to_string(nominal_dt) + " s), sample kept")
                        .what());
      }
    }
    last_t = t;
    ++samples;
    return s;
  }

  static constexpr const char* kTextNames[] = {"sow",    "dtheta_x", "dtheta_y",       "dtheta_z",     "dvel_x",
                                               "dvel_y", "dvel_z",   "odometer_speed", "wheel_speed_2"};

  std::string path;
  ImuFileFormat format;
  double nominal_dt;
  SowUnwrapper unwrapper;
  io_detail::TimeOrderCheck order;
  std::optional<TextTableReader> text;
  std::ifstream binary;
  ReadReport report;
  std::vector<double> v;
  std::string stamp;
  int line = 0;  ///< text: the line; binary: the record number (from 1)
  long long samples = 0;
  TimeNs last_t = 0;
};

ImuFileReader::ImuFileReader(const std::string& path, ImuFileFormat format, const ImuReadOptions& options) {
  checkOptions(path, options);
  impl_ = std::make_unique<Impl>(path, format, options);
  if (format == ImuFileFormat::kText) {
    impl_->text.emplace(path);
  } else {
    impl_->binary.open(path, std::ios::binary);
    if (!impl_->binary) throw InputError(path, 0, "", std::string("cannot open for reading: ") + std::strerror(errno));
  }
}

ImuFileReader::~ImuFileReader() = default;

std::optional<ImuSample> ImuFileReader::next() {
  while (impl_->readRecord()) {
    if (std::optional<ImuSample> s = impl_->assemble()) return s;
  }
  if (impl_->samples == 0) throw InputError(impl_->path, 0, "", "no IMU samples");
  return std::nullopt;
}

const ReadReport& ImuFileReader::report() const { return impl_->report; }

ImuFileFormat imuFileFormatOf(const std::string& path) {
  return std::filesystem::path(path).extension() == ".bin" ? ImuFileFormat::kBinary : ImuFileFormat::kText;
}

namespace {

ReadResult<ImuSample> readWhole(const std::string& path, ImuFileFormat format, const ImuReadOptions& options) {
  ImuFileReader reader(path, format, options);
  return readAllRecords(reader);
}

}  // namespace

ReadResult<ImuSample> readImuTextFile(const std::string& path, const ImuReadOptions& options) {
  return readWhole(path, ImuFileFormat::kText, options);
}

ReadResult<ImuSample> readImuBinaryFile(const std::string& path, const ImuReadOptions& options) {
  return readWhole(path, ImuFileFormat::kBinary, options);
}

ReadResult<ImuSample> readImuFile(const std::string& path, const ImuReadOptions& options) {
  return readWhole(path, imuFileFormatOf(path), options);
}

void writeImuBinaryFile(const std::string& path, const std::vector<ImuSample>& samples) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, 0, "", std::string("cannot open for writing: ") + std::strerror(errno));
  for (const ImuSample& s : samples) {
    const GpsWeekSow ws = toWeekSow(s.t);
    const double v[7] = {ws.sow, s.dtheta.x(), s.dtheta.y(), s.dtheta.z(), s.dvel.x(), s.dvel.y(), s.dvel.z()};
    unsigned char bytes[sizeof v];
    for (std::size_t i = 0; i < 7; ++i) {
      uint64_t bits = 0;
      std::memcpy(&bits, &v[i], sizeof(double));
      for (std::size_t k = 0; k < 8; ++k) bytes[8 * i + k] = static_cast<unsigned char>(bits >> (8 * k));
    }
    out.write(reinterpret_cast<const char*>(bytes), sizeof bytes);
  }
  out.flush();
  if (!out) throw InputError(path, 0, "", "write failed");
}

void writeImuFile(const std::string& path, const std::vector<ImuSample>& samples) {
  std::size_t with_odo = 0;
  for (const ImuSample& s : samples) with_odo += s.odometer_speed.has_value() ? 1 : 0;
  if (with_odo != 0 && with_odo != samples.size()) {
    throw InputError(path, 0, "odometer_speed",
                     "present in " + std::to_string(with_odo) + " of " + std::to_string(samples.size()) +
                         " samples; imu.txt needs it in all or none");
  }
  const bool odo = with_odo != 0;
  io_detail::TextFileWriter w(path);
  w.write(imuFileHeader(odo));
  for (const ImuSample& s : samples) w.write(formatImuLine(s, odo));
  w.close();
}

std::string imuFileHeader(bool odometer_column) {
  return std::string("# imu.txt: increments over the interval ending at SOW, body FRD\n") +
         (odometer_column
              ? "# SOW(s) dtheta_x dtheta_y dtheta_z (rad) dvel_x dvel_y dvel_z (m/s) odometer_speed (m/s)\n"
              : "# SOW(s) dtheta_x dtheta_y dtheta_z (rad) dvel_x dvel_y dvel_z (m/s)\n");
}

std::string formatImuLine(const ImuSample& s, bool odometer_column) {
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, "%s %.16e %.16e %.16e %.16e %.16e %.16e", io_detail::formatSow(s.t).c_str(),
                        s.dtheta.x(), s.dtheta.y(), s.dtheta.z(), s.dvel.x(), s.dvel.y(), s.dvel.z());
  if (odometer_column) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), " %.16e", s.odometer_speed.value());
  }
  return std::string(buf, static_cast<std::size_t>(n)) + "\n";
}

}  // namespace gvins
