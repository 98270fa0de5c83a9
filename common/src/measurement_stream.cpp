#include "gvins/common/measurement_stream.h"

namespace gvins {

TimeNs measurementTime(const Measurement& m) {
  return std::visit([](const auto& x) { return x.t; }, m);
}

int measurementOrderRank(const Measurement& m) {
  // Variant order is IMU, GNSS, odometer, image; the stream order is IMU, odometer, GNSS, image.
  static constexpr int kRank[] = {0, 2, 1, 3};
  return kRank[m.index()];
}

}  // namespace gvins
