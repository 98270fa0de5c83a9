#pragma once
/// The result of reading one data file: its records plus the counted warnings.

#include <vector>

#include "gvins/common/io/read_report.h"

namespace gvins {

/// Records of one file in file (= time) order, and the warnings of the read.
template <class Record>
struct ReadResult {
  std::vector<Record> records;
  ReadReport report;
};

}  // namespace gvins
