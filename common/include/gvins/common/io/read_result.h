#pragma once
/// The result of reading one data file (its records plus the counted warnings), and the common read option.

#include <optional>
#include <utility>
#include <vector>

#include "gvins/common/io/read_report.h"

namespace gvins {

/// Options of the readers whose files carry only SOW.
struct TimeReadOptions {
  int week = 0;  ///< GPS week of the first record (SOW is unwrapped from it; 0 if unknown), [0, 10000]
};

/// Records of one file in file (= time) order, and the warnings of the read.
template <class Record>
struct ReadResult {
  std::vector<Record> records;
  ReadReport report;
};

/// Every record of a record-by-record file reader (ImuFileReader, GnssFileReader, OdometerFileReader,
/// CameraFileReader) and its warnings: the whole-file read functions are this loop over the one parser.
template <class Reader>
auto readAllRecords(Reader& reader) {
  using Record = typename decltype(reader.next())::value_type;
  ReadResult<Record> out;
  while (std::optional<Record> r = reader.next()) out.records.push_back(std::move(*r));
  out.report = reader.report();
  return out;
}

}  // namespace gvins
