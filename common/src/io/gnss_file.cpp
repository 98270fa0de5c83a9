#include "gvins/common/io/gnss_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "text_table.h"

namespace gvins {

using io_detail::TextTableReader;

namespace {
constexpr const char* kNames[] = {"sow",           "latitude",      "longitude",     "height",
                                  "sigma_north",   "sigma_east",    "sigma_down",    "velocity_north",
                                  "velocity_east", "velocity_down", "sigma_velocity_north",
                                  "sigma_velocity_east", "sigma_velocity_down"};

// The position columns of a gnss.pos line (the writer's resolution, which gnssPositionAsStored reproduces).
std::string formatPosition(const Geodetic& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.12f %.12f %.6f", p.lat * kRadToDeg, p.lon * kRadToDeg, p.h);
  return buf;
}

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

struct GnssFileReader::Impl {
  Impl(const std::string& path, int week) : reader(path), unwrapper(week) {}
  TextTableReader reader;
  SowUnwrapper unwrapper;
  io_detail::TimeOrderCheck order;
  ReadReport report;
  std::vector<double> v;
};

GnssFileReader::GnssFileReader(const std::string& path, const TimeReadOptions& options) {
  io_detail::checkWeekOption(path, options.week);
  impl_ = std::make_unique<Impl>(path, options.week);
}

GnssFileReader::~GnssFileReader() = default;

std::optional<GnssFix> GnssFileReader::next() {
  TextTableReader& reader = impl_->reader;
  std::vector<double>& v = impl_->v;
  while (reader.next()) {
    reader.requireColumns({7, 13}, "7 or 13");
    const std::size_t columns = reader.columns();
    v.resize(columns);
    v[0] = reader.sow();
    for (std::size_t i = 1; i < columns; ++i) v[i] = reader.number(i, kNames[i]);
    if (std::abs(v[1]) > 90.0) reader.fail(kNames[1], "must be within [-90, 90] deg, got " + show(v[1]));
    if (std::abs(v[2]) > 180.0) reader.fail(kNames[2], "must be within [-180, 180] deg, got " + show(v[2]));
    if (v[3] < -1e4 || v[3] > 1e5) reader.fail(kNames[3], "must be within [-10000, 100000] m, got " + show(v[3]));
    for (std::size_t i : {4u, 5u, 6u, 10u, 11u, 12u}) {
      if (i < columns && v[i] < 0.0) reader.fail(kNames[i], "must be > 0, got " + show(v[i]));
    }
    const TimeNs t = impl_->unwrapper.toTime(v[0]);
    // Order first, so that a duplicated σ = 0 line counts as a duplicate, not twice as σ = 0.
    if (!impl_->order.accept(reader, t, v, "", impl_->report)) continue;
    bool skip = false;
    for (std::size_t i : {4u, 5u, 6u}) {
      if (v[i] == 0.0 && !skip) {
        impl_->report.warn(read_warning::kGnssSigmaZero,
                           reader.location(kNames[i], "must be > 0, got 0; epoch skipped"));
        skip = true;
      }
    }
    if (skip) continue;

    GnssFix f;
    f.t = t;
    f.position = Geodetic{v[1] * kDegToRad, v[2] * kDegToRad, v[3]};
    f.std_ned = Eigen::Vector3d(v[4], v[5], v[6]);
    f.state = GnssFixState::kFixed;
    if (columns == 13) {
      bool velocity_ok = true;
      for (std::size_t i : {10u, 11u, 12u}) {
        if (v[i] == 0.0 && velocity_ok) {
          impl_->report.warn(read_warning::kGnssVelocitySigmaZero,
                             reader.location(kNames[i], "must be > 0, got 0; velocity dropped"));
          velocity_ok = false;
        }
      }
      if (velocity_ok) {
        f.velocity_ned = Eigen::Vector3d(v[7], v[8], v[9]);
        f.velocity_std_ned = Eigen::Vector3d(v[10], v[11], v[12]);
      }
    }
    return f;
  }
  return std::nullopt;
}

const ReadReport& GnssFileReader::report() const { return impl_->report; }

ReadResult<GnssFix> readGnssFile(const std::string& path, const TimeReadOptions& options) {
  GnssFileReader reader(path, options);
  return readAllRecords(reader);
}

void writeGnssFile(const std::string& path, const std::vector<GnssFix>& fixes) {
  std::size_t with_vel = 0;
  for (const GnssFix& f : fixes) with_vel += (f.velocity_ned && f.velocity_std_ned) ? 1 : 0;
  if (with_vel != 0 && with_vel != fixes.size()) {
    throw InputError(path, 0, "velocity_ned",
                     "present in " + std::to_string(with_vel) + " of " + std::to_string(fixes.size()) +
                         " fixes; gnss.pos needs it in all or none");
  }
  const bool vel = with_vel != 0;
  io_detail::TextFileWriter w(path);
  w.write(gnssFileHeader(vel));
  for (const GnssFix& f : fixes) w.write(formatGnssLine(f, vel));
  w.close();
}

std::string gnssFileHeader(bool velocity_columns) {
  return std::string("# gnss.pos: antenna position, WGS84\n") +
         (velocity_columns ? "# SOW(s) lat(deg) lon(deg) h(m) sigma_n sigma_e sigma_d (m) vn ve vd (m/s) sigma_vn "
                             "sigma_ve sigma_vd (m/s)\n"
                           : "# SOW(s) lat(deg) lon(deg) h(m) sigma_n sigma_e sigma_d (m)\n");
}

std::string formatGnssLine(const GnssFix& f, bool velocity_columns) {
  char buf[512];
  int n = std::snprintf(buf, sizeof buf, "%s %s %.16e %.16e %.16e", io_detail::formatSow(f.t).c_str(),
                        formatPosition(f.position).c_str(), f.std_ned.x(), f.std_ned.y(), f.std_ned.z());
  if (velocity_columns) {
    const Eigen::Vector3d& vn = f.velocity_ned.value();
    const Eigen::Vector3d& vs = f.velocity_std_ned.value();
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), " %.16e %.16e %.16e %.16e %.16e %.16e",
                       vn.x(), vn.y(), vn.z(), vs.x(), vs.y(), vs.z());
  }
  return std::string(buf, static_cast<std::size_t>(n)) + "\n";
}

Geodetic gnssPositionAsStored(const Geodetic& p) {
  const std::string text = formatPosition(p);
  double v[3] = {0.0, 0.0, 0.0};
  const char* c = text.data();
  const char* const end = text.data() + text.size();
  for (double& x : v) {
    while (c < end && *c == ' ') ++c;
    const auto [next, ec] = std::from_chars(c, end, x);
    GVINS_ASSERT(ec == std::errc(), "gnss position text does not parse");
    c = next;
  }
  // The reader's conversion (readGnssFile).
  return Geodetic{v[0] * kDegToRad, v[1] * kDegToRad, v[2]};
}

}  // namespace gvins
