// PosePairSpill (pose_pair_spill.h): what goes to the temporary file comes back bit for bit, in order, as often as
// asked, with pairs added between the readings.
#include "gvins/tools/pose_pair_spill.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace gvins::tools {
namespace {

StampedPose pose(int k) {
  StampedPose p;
  p.t = 1'000'000'000LL * k + 7;
  // Values whose last bits a text round trip would lose, a NaN (a diverged run) and a non-normalized quaternion.
  p.p = Eigen::Vector3d(std::sqrt(2.0) * k, -1e-300 * k, k == 3 ? std::numeric_limits<double>::quiet_NaN() : 1.0 / 3);
  p.q = Eigen::Quaterniond(0.5 + 1e-17 * k, 0.1 * k, -0.2, 0.3);
  return p;
}

bool sameBits(const StampedPose& a, const StampedPose& b) {
  return a.t == b.t && std::memcmp(a.p.data(), b.p.data(), sizeof(double) * 3) == 0 &&
         std::memcmp(a.q.coeffs().data(), b.q.coeffs().data(), sizeof(double) * 4) == 0;
}

TEST(PosePairSpill, GivesBackWhatWentInBitForBitAndInOrder) {
  PosePairSpill spill;
  for (int k = 0; k < 5; ++k) spill.add(pose(k), pose(100 + k));
  for (int reading = 0; reading < 2; ++reading) {
    int k = 0;
    spill.forEach([&](const StampedPose& truth, const StampedPose& est) {
      EXPECT_TRUE(sameBits(truth, pose(k))) << k;
      EXPECT_TRUE(sameBits(est, pose(100 + k))) << k;
      ++k;
    });
    EXPECT_EQ(k, 5);
  }
  spill.add(pose(5), pose(105));  // appended after a reading
  EXPECT_EQ(spill.size(), 6u);
  std::vector<TimeNs> times;
  spill.forEach([&](const StampedPose& truth, const StampedPose&) { times.push_back(truth.t); });
  ASSERT_EQ(times.size(), 6u);
  EXPECT_EQ(times.back(), pose(5).t);
}

}  // namespace
}  // namespace gvins::tools
