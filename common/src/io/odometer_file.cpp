#include "gvins/common/io/odometer_file.h"

#include <cstdio>
#include <string>

#include "gvins/common/error.h"
#include "text_table.h"

namespace gvins {

struct OdometerFileReader::Impl {
  Impl(const std::string& path, int week) : reader(path), unwrapper(week) {}
  io_detail::TextTableReader reader;
  SowUnwrapper unwrapper;
  io_detail::TimeOrderCheck order;
  ReadReport report;
  std::size_t columns = 0;
  std::vector<double> v;
  std::vector<std::string> names;
};

OdometerFileReader::OdometerFileReader(const std::string& path, const TimeReadOptions& options) {
  io_detail::checkWeekOption(path, options.week);
  impl_ = std::make_unique<Impl>(path, options.week);
}

OdometerFileReader::~OdometerFileReader() = default;

std::optional<OdometerSample> OdometerFileReader::next() {
  Impl& m = *impl_;
  while (m.reader.next()) {
    m.reader.requireMinColumns(2);
    if (m.columns == 0) {
      m.columns = m.reader.columns();
      m.names = {"sow", "speed"};
      for (std::size_t i = 2; i < m.columns; ++i) m.names.push_back("wheel_speed_" + std::to_string(i - 1));
    }
    m.v.resize(m.columns);
    m.v[0] = m.reader.sow();
    for (std::size_t i = 1; i < m.columns; ++i) m.v[i] = m.reader.number(i, m.names[i].c_str());
    const TimeNs t = m.unwrapper.toTime(m.v[0]);
    if (!m.order.accept(m.reader, t, m.v, "", m.report)) continue;
    OdometerSample s;
    s.t = t;
    s.speed = m.v[1];
    s.wheel_speeds.assign(m.v.begin() + 2, m.v.end());
    return s;
  }
  return std::nullopt;
}

const ReadReport& OdometerFileReader::report() const { return impl_->report; }

ReadResult<OdometerSample> readOdometerFile(const std::string& path, const TimeReadOptions& options) {
  OdometerFileReader reader(path, options);
  return readAllRecords(reader);
}

void writeOdometerFile(const std::string& path, const std::vector<OdometerSample>& samples) {
  const std::size_t wheels = samples.empty() ? 0 : samples.front().wheel_speeds.size();
  for (const OdometerSample& s : samples) {
    if (s.wheel_speeds.size() != wheels) {
      throw InputError(path, 0, "wheel_speeds",
                       "samples have " + std::to_string(wheels) + " and " + std::to_string(s.wheel_speeds.size()) +
                           " wheel speeds; odometer.txt needs the same count on every line");
    }
  }
  io_detail::TextFileWriter w(path);
  w.write(odometerFileHeader(wheels));
  for (const OdometerSample& s : samples) w.write(formatOdometerLine(s));
  w.close();
}

std::string odometerFileHeader(std::size_t wheels) {
  std::string s = "# odometer.txt\n# SOW(s) speed(m/s)";
  for (std::size_t i = 0; i < wheels; ++i) s += " wheel_speed_" + std::to_string(i + 1) + "(m/s)";
  return s + "\n";
}

std::string formatOdometerLine(const OdometerSample& sample) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s %.16e", io_detail::formatSow(sample.t).c_str(), sample.speed);
  std::string line = buf;
  for (double ws : sample.wheel_speeds) {
    std::snprintf(buf, sizeof buf, " %.16e", ws);
    line += buf;
  }
  return line + "\n";
}

}  // namespace gvins
