#pragma once
/// The measurement stream (DESIGN §2): one interface that yields time-ordered measurements. A dataset reader
/// implements it, and so does the simulator (in-process, without touching the disk).

#include <optional>
#include <variant>

#include "gvins/common/measurements.h"

namespace gvins {

/// Any one measurement.
using Measurement = std::variant<ImuSample, GnssFix, OdometerSample, ImageFrame>;

/// Time of any measurement.
TimeNs measurementTime(const Measurement& m);

/// A source of measurements in non-decreasing time order. At equal times the order is IMU, odometer, GNSS,
/// image, so that a GNSS fix at an IMU timestamp sees that IMU sample first.
class MeasurementStream {
 public:
  virtual ~MeasurementStream() = default;
  /// The next measurement, or nullopt at the end of the stream. Throws InputError on bad data.
  virtual std::optional<Measurement> next() = 0;
};

/// Rank used to order measurements with equal timestamps (see MeasurementStream).
int measurementOrderRank(const Measurement& m);

}  // namespace gvins
