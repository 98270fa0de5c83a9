#include "gvins/common/measurement_stream.h"

#include <algorithm>
#include <utility>

namespace gvins {

TimeNs measurementTime(const Measurement& m) {
  return std::visit([](const auto& x) { return x.t; }, m);
}

int measurementOrderRank(const Measurement& m) {
  // Variant order is IMU, GNSS, odometer, image; the stream order is IMU, odometer, GNSS, image.
  static constexpr int kRank[] = {0, 2, 1, 3};
  return kRank[m.index()];
}

VectorStream::VectorStream(std::vector<Measurement> measurements) : all_(std::move(measurements)) {
  std::stable_sort(all_.begin(), all_.end(), [](const Measurement& a, const Measurement& b) {
    const TimeNs ta = measurementTime(a), tb = measurementTime(b);
    return ta != tb ? ta < tb : measurementOrderRank(a) < measurementOrderRank(b);
  });
}

std::optional<Measurement> VectorStream::next() {
  if (next_ >= all_.size()) return std::nullopt;
  return all_[next_++];
}

std::vector<Measurement> drainStream(MeasurementStream& stream) {
  std::vector<Measurement> all;
  while (std::optional<Measurement> m = stream.next()) all.push_back(std::move(*m));
  return all;
}

}  // namespace gvins
