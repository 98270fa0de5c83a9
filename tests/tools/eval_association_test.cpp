// Association edge cases: evo nearest (not one-to-one, inclusive tolerance, first index on ties, shorter
// trajectory drives) and rpg greedy one-to-one (strict tolerance).
#include <gtest/gtest.h>

#include "gvins/tools/trajectory_association.h"

namespace gvins::tools {
namespace {

std::vector<StampedPose> stamps(const std::vector<double>& seconds) {
  std::vector<StampedPose> out;
  for (double s : seconds) {
    StampedPose p;
    p.t = secondsToNs(s);
    out.push_back(p);
  }
  return out;
}

using Idx = std::vector<std::size_t>;

TEST(EvalAssociation, NearestIsNotOneToOne) {
  // The evo case: est 0.098 and 0.102 both match truth 0.1 (est has fewer poses, so it drives).
  const auto truth = stamps({0.0, 0.1, 0.2, 0.3});
  const auto est = stamps({0.098, 0.102});
  const Association a = associate(truth, est);
  EXPECT_EQ(a.est_index, (Idx{0, 1}));
  EXPECT_EQ(a.truth_index, (Idx{1, 1}));
}

TEST(EvalAssociation, NearestToleranceIsInclusive) {
  const auto truth = stamps({1.0, 2.0, 3.0});
  const auto est = stamps({1.01, 2.0100001, 2.99});
  const Association a = associate(truth, est);
  EXPECT_EQ(a.est_index, (Idx{0, 2}));
  EXPECT_EQ(a.truth_index, (Idx{0, 2}));
}

TEST(EvalAssociation, NearestTieGoesToFirstIndex) {
  const auto truth = stamps({1.0, 1.004, 1.008});
  const auto est = stamps({1.006, 5.0});  // exactly between 1.004 and 1.008 (integer ns)
  const Association a = associate(truth, est);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a.truth_index[0], 1u);
}

TEST(EvalAssociation, ShorterTrajectoryDrivesEqualLengthUsesEstimate) {
  // Truth shorter: every truth stamp looks for its nearest estimate.
  const auto truth = stamps({0.0, 1.0});
  const auto est = stamps({0.0, 0.005, 0.009, 1.002});
  Association a = associate(truth, est);
  EXPECT_EQ(a.truth_index, (Idx{0, 1}));
  EXPECT_EQ(a.est_index, (Idx{0, 3}));
  // Equal length: the estimate drives (evo: the second trajectory is "long" only if strictly longer).
  const auto truth2 = stamps({0.0, 0.004, 1.0});
  const auto est2 = stamps({0.001, 0.003, 5.0});
  a = associate(truth2, est2);
  EXPECT_EQ(a.est_index, (Idx{0, 1}));
  EXPECT_EQ(a.truth_index, (Idx{0, 1}));
}

TEST(EvalAssociation, EmptyAndDisjoint) {
  EXPECT_EQ(associate(stamps({}), stamps({1.0})).size(), 0u);
  EXPECT_EQ(associate(stamps({1.0, 2.0}), stamps({})).size(), 0u);
  EXPECT_EQ(associate(stamps({1.0, 2.0}), stamps({3.0, 4.0})).size(), 0u);
}

TEST(EvalAssociation, MaxDtOption) {
  const auto truth = stamps({0.0, 1.0, 2.0});
  const auto est = stamps({0.05, 1.02, 2.2});
  AssociationOptions o;
  o.max_dt = secondsToNs(0.1);
  const Association a = associate(truth, est, o);
  EXPECT_EQ(a.est_index, (Idx{0, 1}));
}

TEST(EvalAssociation, GreedyUniqueIsOneToOneAndStrict) {
  AssociationOptions o;
  o.mode = AssociationMode::kGreedyUnique;
  o.max_dt = secondsToNs(0.02);
  const auto truth = stamps({0.0, 0.1, 0.2, 0.3});
  const auto est = stamps({0.098, 0.102, 0.22, 0.28});
  const Association a = associate(truth, est, o);
  // 0.102 -> 0.1 (|dt| 0.002) and 0.098 -> 0.1 tie; est 0.098 sorts first and takes 0.1; 0.102 has no
  // other truth within 0.02. 0.22 is exactly 0.02 from 0.2: strict, rejected. 0.28 -> 0.3 (0.02): rejected.
  EXPECT_EQ(a.est_index, (Idx{0}));
  EXPECT_EQ(a.truth_index, (Idx{1}));
  const auto est2 = stamps({0.099, 0.199, 0.3});
  const Association b = associate(truth, est2, o);
  EXPECT_EQ(b.est_index, (Idx{0, 1, 2}));
  EXPECT_EQ(b.truth_index, (Idx{1, 2, 3}));
}

TEST(EvalAssociation, GreedyUniquePrefersSmallestDt) {
  AssociationOptions o;
  o.mode = AssociationMode::kGreedyUnique;
  o.max_dt = secondsToNs(0.02);
  const auto truth = stamps({1.0});
  const auto est = stamps({0.99, 1.001, 1.01});
  const Association a = associate(truth, est, o);
  EXPECT_EQ(a.est_index, (Idx{1}));
  EXPECT_EQ(a.truth_index, (Idx{0}));
}

}  // namespace
}  // namespace gvins::tools
