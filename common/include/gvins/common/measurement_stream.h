#pragma once
/// The measurement stream (DESIGN §2): one interface that yields time-ordered measurements. A dataset reader
/// implements it, and so does the simulator (in-process, without touching the disk).

#include <cstddef>
#include <optional>
#include <variant>
#include <vector>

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

namespace gvins {

/// Measurements held in memory, replayed in stream order (sorted by time, then by measurementOrderRank; the order
/// of equal keys is kept). For tests and benchmarks that build a stream by hand or replay a recorded one (e.g.
/// rendered frames, so that a benchmark times the estimator alone).
class VectorStream final : public MeasurementStream {
 public:
  explicit VectorStream(std::vector<Measurement> measurements);
  std::optional<Measurement> next() override;
  /// Starts the replay again from the first measurement.
  void rewind() { next_ = 0; }
  std::size_t size() const { return all_.size(); }

 private:
  std::vector<Measurement> all_;
  std::size_t next_ = 0;
};

/// Every measurement of `stream`, in its order (drains it).
std::vector<Measurement> drainStream(MeasurementStream& stream);

}  // namespace gvins
