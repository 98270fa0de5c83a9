#pragma once
// Two camera measurement streams read side by side to their ends (a whole and a streamed simulation of the same
// scenario): the test fails at the first record that differs in kind, time or any value, bit for bit, a frame's
// pixels and true pose included. Shared by the camera-stream and the streamed-world tests.

#include <cstddef>
#include <cstring>
#include <optional>

#include <gtest/gtest.h>

#include "gvins/simulator/camera_stream.h"

namespace gvins::test {

/// What the two streams yielded (the same for both when the comparison passed).
struct StreamCounts {
  std::size_t records = 0, frames = 0, fixes = 0, float_fixes = 0;
};

template <typename T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// Reads `a` and `b` to their ends; a difference is a fatal failure (check HasFatalFailure() after). `n` gets the
/// counts.
inline void expectSameCameraStreams(sim::CameraMeasurementStream& a, sim::CameraMeasurementStream& b,
                                    StreamCounts* n) {
  for (;;) {
    const std::optional<Measurement> x = a.next();
    const std::optional<Measurement> y = b.next();
    ASSERT_EQ(x.has_value(), y.has_value()) << "after " << n->records << " records";
    if (!x) return;
    ASSERT_EQ(x->index(), y->index()) << "record " << n->records;
    ASSERT_EQ(measurementTime(*x), measurementTime(*y)) << "record " << n->records;
    if (const auto* i = std::get_if<ImuSample>(&*x)) {
      const auto& j = std::get<ImuSample>(*y);
      ASSERT_TRUE(i->dtheta == j.dtheta && i->dvel == j.dvel && i->dt == j.dt &&
                  i->odometer_speed.has_value() == j.odometer_speed.has_value() &&
                  (!i->odometer_speed || sameBits(*i->odometer_speed, *j.odometer_speed)))
          << "IMU record " << n->records;
    } else if (const auto* g = std::get_if<GnssFix>(&*x)) {
      const auto& k = std::get<GnssFix>(*y);
      ASSERT_TRUE(sameBits(g->position.lat, k.position.lat) && sameBits(g->position.lon, k.position.lon) &&
                  sameBits(g->position.h, k.position.h) && g->std_ned == k.std_ned && g->state == k.state)
          << "GNSS fix " << n->records;
      ++n->fixes;
      if (g->state == GnssFixState::kFloat) ++n->float_fixes;
    } else if (const auto* o = std::get_if<OdometerSample>(&*x)) {
      ASSERT_TRUE(sameBits(o->speed, std::get<OdometerSample>(*y).speed)) << "odometer sample " << n->records;
    } else {
      const auto& f = std::get<ImageFrame>(*x);
      const auto& h = std::get<ImageFrame>(*y);
      ASSERT_TRUE(f.image && h.image);
      ASSERT_EQ(f.image->pixels, h.image->pixels) << "frame " << n->frames;
      EXPECT_TRUE(a.lastFrame()->T_w_c.matrix() == b.lastFrame()->T_w_c.matrix()) << "frame " << n->frames;
      ++n->frames;
    }
    ++n->records;
  }
}

}  // namespace gvins::test
