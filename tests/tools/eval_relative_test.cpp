// Relative errors over travelled distance: hand-computed circle cases, the gap case (no rpg index shift),
// and the O(N log N) pair search against the rpg linear scan.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gvins/common/rotation.h"
#include "gvins/tools/relative_errors.h"
#include "gvins/tools/trajectory_association.h"

namespace gvins::tools {
namespace {

constexpr double kRadius = 40.0;
constexpr double kStep = 0.5;  // arc length between samples (m)

// Planar circle (NED, z = 0), heading tangent; sample k at arc length s_k = k·kStep.
std::vector<StampedPose> circle(int n) {
  std::vector<StampedPose> out;
  for (int k = 0; k < n; ++k) {
    const double phi = k * kStep / kRadius;
    StampedPose p;
    p.t = static_cast<TimeNs>(k) * 100'000'000;
    p.p = Eigen::Vector3d(kRadius * std::sin(phi), kRadius * (1.0 - std::cos(phi)), 0.0);
    p.q = Eigen::Quaterniond(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()));
    out.push_back(p);
  }
  return out;
}

// Estimate with known drift: positions scaled by (1 + k) about the start, and a body-frame heading
// drift growing with arc length: R_est = R_gt Rz(β s).
std::vector<StampedPose> drifted(const std::vector<StampedPose>& truth, double k, double beta) {
  std::vector<StampedPose> est;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    StampedPose e = truth[i];
    e.p = (1.0 + k) * truth[i].p;
    e.q = truth[i].q * Eigen::Quaterniond(Eigen::AngleAxisd(beta * i * kStep, Eigen::Vector3d::UnitZ()));
    est.push_back(e);
  }
  return est;
}

double chordOf(int m) { return 2.0 * kRadius * std::sin(m * kStep / (2.0 * kRadius)); }

// Expected pair end of start i: j = i + m while inside the trajectory, else the last pose if its path is
// within tolerance (the tail starts); -1 when no end qualifies.
long expectedEnd(int i, int n, double d) {
  const double c = chordOf(1);
  const int m = static_cast<int>(std::lround(d / c));
  if (i + m <= n - 1) return i + m;
  return std::fabs((n - 1 - i) * c - d) < 0.2 * d ? n - 1 : -1;
}

TEST(EvalRelative, CircleWithScaleAndHeadingDriftMatchesClosedForm) {
  const int n = 1200;  // 600 m, 2.4 laps
  const double k = 0.004;
  const double beta = 0.01 * kDegToRad;  // rad per m of arc
  const auto truth = circle(n);
  const auto est = drifted(truth, k, beta);
  RelativeErrorOptions opt;
  opt.distances_m = {50.0, 100.0};
  const auto res = relativeErrors(truth, est, 1.0, opt);
  ASSERT_EQ(res.size(), 2u);
  for (const RelativeErrorAtDistance& r : res) {
    const double d = r.distance_m;
    std::vector<IndexPair> expected_pairs;
    for (int i = 0; i < n; ++i) {
      const long j = expectedEnd(i, n, d);
      if (j >= 0) expected_pairs.push_back({static_cast<std::size_t>(i), static_cast<std::size_t>(j)});
    }
    ASSERT_EQ(r.pairs, expected_pairs) << d;
    double sum_rte = 0.0;
    double sum_rre = 0.0;
    for (std::size_t p = 0; p < r.pairs.size(); ++p) {
      const IndexPair& pr = r.pairs[p];
      const int m = static_cast<int>(pr.j - pr.i);
      // E = dT_gt⁻¹ dT_est: rotation Rz(β m step), translation dR_gtᵀ((1+k) Rz(−β s_i) v − v), |v| = chord.
      const double theta = beta * pr.i * kStep;
      const double expected_t = chordOf(m) * std::sqrt((1 + k) * (1 + k) - 2 * (1 + k) * std::cos(theta) + 1.0);
      const double expected_r = beta * m * kStep * kRadToDeg;
      EXPECT_NEAR(r.trans_m[p], expected_t, 1e-9);
      EXPECT_NEAR(r.trans_percent[p], expected_t / d * 100.0, 1e-9);
      EXPECT_NEAR(r.rot_deg[p], expected_r, 1e-9);
      sum_rte += expected_t / d * 100.0;
      sum_rre += expected_r;
    }
    EXPECT_NEAR(r.rte_percent.mean, sum_rte / r.pairs.size(), 1e-9);
    EXPECT_NEAR(r.rre_deg.mean, sum_rre / r.pairs.size(), 1e-9);
    // The full-length pairs dominate: the median RRE is β·m·step.
    EXPECT_NEAR(r.rre_deg.median, beta * std::lround(d / chordOf(1)) * kStep * kRadToDeg, 1e-9);
  }
}

TEST(EvalRelative, PureScaleDriftGivesChordProportionalRte) {
  const auto truth = circle(400);
  const auto est = drifted(truth, 0.01, 0.0);
  RelativeErrorOptions opt;
  opt.distances_m = {50.0};
  const auto r = relativeErrors(truth, est, 1.0, opt).front();
  ASSERT_GT(r.pairs.size(), 250u);
  const int m = static_cast<int>(std::lround(50.0 / chordOf(1)));
  EXPECT_NEAR(r.rte_percent.max, 0.01 * chordOf(m) / 50.0 * 100.0, 1e-10);
  for (std::size_t p = 0; p < r.pairs.size(); ++p) {
    EXPECT_NEAR(r.trans_m[p], 0.01 * chordOf(static_cast<int>(r.pairs[p].j - r.pairs[p].i)), 1e-10);
  }
  EXPECT_NEAR(r.rre_deg.max, 0.0, 1e-9);
  // The sim3 scale enters: scaling the estimate back removes the error.
  const auto fixed = relativeErrors(truth, est, 1.0 / 1.01, opt).front();
  EXPECT_LT(fixed.rte_percent.max, 1e-10);
}

TEST(EvalRelative, GapDoesNotShiftPairs) {
  // Estimate with a hole of 60 samples (30 m): starts just before the hole find no end within tolerance
  // only if the hole is large; here every start still pairs with the pose closest to D_i + d on the
  // associated truth path, and the start index is the one searched from.
  const auto truth_full = circle(600);
  auto est_full = drifted(truth_full, 0.003, 0.02 * kDegToRad);
  std::vector<StampedPose> est;
  for (std::size_t i = 0; i < est_full.size(); ++i) {
    if (i >= 200 && i < 260) continue;
    est.push_back(est_full[i]);
  }
  const Association a = associate(truth_full, est);
  const auto gt = selectPoses(truth_full, a.truth_index);
  const auto es = selectPoses(est, a.est_index);
  ASSERT_EQ(gt.size(), 540u);
  RelativeErrorOptions opt;
  opt.distances_m = {50.0};
  const auto r = relativeErrors(gt, es, 1.0, opt).front();
  const std::vector<double> D = cumulativeDistances(gt);
  // Starts whose nearest end falls in the hole vanish (the jump over the hole is a 30 m chord).
  ASSERT_LT(r.pairs.size(), gt.size());
  std::vector<std::size_t> ends_by_position;
  for (std::size_t p = 0; p < r.pairs.size(); ++p) {
    const IndexPair& pr = r.pairs[p];
    EXPECT_LT(std::fabs(D[pr.j] - D[pr.i] - 50.0), 10.0);
    // Error at the real start: recompute directly.
    const Eigen::Isometry3d Tgi = Eigen::Translation3d(gt[pr.i].p) * gt[pr.i].q;
    const Eigen::Isometry3d Tgj = Eigen::Translation3d(gt[pr.j].p) * gt[pr.j].q;
    const Eigen::Isometry3d Tei = Eigen::Translation3d(es[pr.i].p) * es[pr.i].q;
    const Eigen::Isometry3d Tej = Eigen::Translation3d(es[pr.j].p) * es[pr.j].q;
    const Eigen::Isometry3d E = (Tgi.inverse() * Tgj).inverse() * (Tei.inverse() * Tej);
    EXPECT_NEAR(r.trans_m[p], E.translation().norm(), 1e-12);
    ends_by_position.push_back(pr.j);
  }
  // rpg's bug would pair start p (list position) with ends_by_position[p]; show that differs here, so the
  // test exercises the gap: at least one position p has pairs[p].i != p.
  bool shifted = false;
  for (std::size_t p = 0; p < r.pairs.size(); ++p) shifted = shifted || r.pairs[p].i != p;
  EXPECT_TRUE(shifted);
  // And the shifted pairing would span a wrong distance for some pair.
  double worst = 0.0;
  for (std::size_t p = 0; p < ends_by_position.size(); ++p) {
    if (ends_by_position[p] >= p) worst = std::max(worst, std::fabs(D[ends_by_position[p]] - D[p] - 50.0));
  }
  EXPECT_GT(worst, 5.0) << worst;
}

TEST(EvalRelative, EvoConsecutivePairsResetThePathAtEachId) {
  // Steps of 1 m with a stationary pose: path 0,1,2,2,3,4,5,6,7 at k = 0..8; d = 2.5.
  std::vector<StampedPose> poses;
  const double x[] = {0, 1, 2, 2, 3, 4, 5, 6, 7};
  for (double v : x) {
    StampedPose p;
    p.p = Eigen::Vector3d(v, 0, 0);
    poses.push_back(p);
  }
  // Accumulated since the last id: k=4 reaches 3 >= 2.5 -> id 4; then k=7 reaches 3 -> id 7.
  const std::vector<IndexPair> expected = {{4, 7}};
  EXPECT_EQ(evoConsecutivePairs(poses, 2.5), expected);
  const std::vector<IndexPair> unit = {{1, 2}, {2, 4}, {4, 5}, {5, 6}, {6, 7}, {7, 8}};
  EXPECT_EQ(evoConsecutivePairs(poses, 1.0), unit);
}

TEST(EvalRelative, TooFewPairsGiveEmptyResult) {
  const auto truth = circle(400);
  RelativeErrorOptions opt;
  opt.distances_m = {50.0, 300.0};
  auto r = relativeErrors(truth, truth, 1.0, opt);
  EXPECT_GT(r[0].pairs.size(), 2u);
  EXPECT_TRUE(r[1].pairs.empty());  // 200 m of path: no 300 m sub-trajectory
  EXPECT_EQ(r[1].rte_percent.n, 0u);
  opt.min_pairs = 100000;
  r = relativeErrors(truth, truth, 1.0, opt);
  EXPECT_TRUE(r[0].pairs.empty());
}

std::vector<double> randomCumulative(std::mt19937_64& rng, std::size_t n, bool dyadic) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> step(0.0, 2.0);
  std::uniform_int_distribution<int> units(1, 4);
  std::vector<double> D(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    const int c = kind(rng);
    double inc = 0.0;
    if (c < 3) {
      inc = 0.0;  // plateau: stationary
    } else if (dyadic) {
      inc = 0.25 * units(rng);  // exact binary values -> exact ties
    } else {
      inc = step(rng);
    }
    D[k] = D[k - 1] + inc;
  }
  return D;
}

TEST(EvalRelative, FastPairSearchEqualsBruteForceWithPlateausAndTies) {
  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 300; ++trial) {
    const bool dyadic = trial % 2 == 0;
    const std::size_t n = 2 + static_cast<std::size_t>(trial % 97) * 3;
    const std::vector<double> D = randomCumulative(rng, n, dyadic);
    for (double d : {0.125, 1.0, 2.375, 5.0, 10.5, 37.0}) {
      for (double ratio : {0.2, 0.05, 0.5}) {
        const auto fast = findDistancePairs(D, d, ratio * d);
        const auto slow = findDistancePairsBruteForce(D, d, ratio * d);
        ASSERT_EQ(fast, slow) << "trial " << trial << " d " << d << " ratio " << ratio;
      }
    }
  }
}

TEST(EvalRelative, TieBreaksToEarliestEndAndToleranceIsStrict) {
  // D: 0, 1, 1, 1, 3 with d = 2 from start 0: |1−2| = |3−2| = 1; the earliest j (1) wins.
  const std::vector<double> D = {0.0, 1.0, 1.0, 1.0, 3.0};
  const std::vector<IndexPair> loose = {{0, 1}, {1, 4}, {2, 4}, {3, 4}};
  EXPECT_EQ(findDistancePairs(D, 2.0, 1.5), loose);
  // max_diff 1: an error of exactly 1 is rejected (strict), so start 0 has no end.
  const std::vector<IndexPair> strict = {{1, 4}, {2, 4}, {3, 4}};
  EXPECT_EQ(findDistancePairs(D, 2.0, 1.0), strict);
  EXPECT_EQ(findDistancePairsBruteForce(D, 2.0, 1.0), strict);
}

}  // namespace
}  // namespace gvins::tools
