// The streaming scorer (gins_run_scorer.h) against the batch scorer (scoreGinsRun on the kept records) on the same
// ci_gins run, figure for figure and exactly; and the streamed pair finder against rpg's linear scan.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "ci_gins_simulation.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/gins_run_scorer.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/relative_errors.h"
#include "gvins/tools/run_config.h"

namespace gvins {
namespace {

using tools::GinsSeedFigures;

// NaN == NaN here: a relative error the run is too short for is NaN in both.
void expectSame(double a, double b, const char* what) {
  if (std::isnan(a) && std::isnan(b)) return;
  EXPECT_EQ(a, b) << what;
}

void expectSameFigures(const GinsSeedFigures& batch, const GinsSeedFigures& streamed) {
  expectSame(batch.horiz_rms_m, streamed.horiz_rms_m, "horiz_rms_m");
  expectSame(batch.roll_rms_deg, streamed.roll_rms_deg, "roll");
  expectSame(batch.pitch_rms_deg, streamed.pitch_rms_deg, "pitch");
  expectSame(batch.yaw_rms_deg, streamed.yaw_rms_deg, "yaw");
  expectSame(batch.ate_m, streamed.ate_m, "ate");
  expectSame(batch.are_deg, streamed.are_deg, "are");
  expectSame(batch.outage_drift_rms_m, streamed.outage_drift_rms_m, "outage drift");
  EXPECT_EQ(batch.outages, streamed.outages);
  expectSame(batch.max_position_error_m, streamed.max_position_error_m, "max error");
  EXPECT_EQ(batch.finite, streamed.finite);
  for (size_t k = 0; k < batch.rte_percent.size(); ++k) {
    expectSame(batch.rte_percent[k], streamed.rte_percent[k], "rte");
    expectSame(batch.rre_deg[k], streamed.rre_deg[k], "rre");
  }
  EXPECT_EQ(batch.nees_time_s, streamed.nees_time_s);
  EXPECT_EQ(batch.nees_pos, streamed.nees_pos);
  EXPECT_EQ(batch.nees_att, streamed.nees_att);
  EXPECT_EQ(batch.nees_yaw, streamed.nees_yaw);
  EXPECT_EQ(tools::scenarioMetrics(batch), tools::scenarioMetrics(streamed));
}

// Two laps with GNSS outages (tests/data/scenarios/scorer_two_laps.yaml): outages inside the run and pairs at every
// relative distance, so that every figure is exercised.
const sim::Simulator& twoLaps() {
  static const sim::Simulator s(sim::loadScenario(std::string(GVINS_TEST_DATA_DIR) + "/scenarios/scorer_two_laps.yaml",
                                                  GVINS_SOURCE_DIR));
  return s;
}

// One run of `sim` with the records kept and the scorer watching; both scorers get the same run.
void compareOnRun(const sim::Simulator& sim, double skip_s, EstimatorMode mode = EstimatorMode::kGins) {
  tools::RunConfig rc = tools::runConfigForDataset(sim.sensors(), std::nullopt);
  tools::applyMode(&rc, "gins", false);
  rc.estimator.compute_covariance = true;  // the NEES series
  tools::GinsRunScorer scorer(sim, skip_s, mode);
  tools::GinsRunOptions options;
  options.observer = &scorer;
  const std::unique_ptr<MeasurementStream> stream = sim.stream();
  tools::GinsRunResult run = tools::runGins(*stream, rc, options);
  ASSERT_GT(run.trajectory.size(), 1000u);
  // What the scorer holds before finish() (the newest pose waits there to learn whether it is the last): the poses
  // after skip_s whose 200 m pair is not settled yet (D_k + 200 m beyond the path length so far), i.e. the last
  // 200 m of path, not the run.
  std::vector<StampedPose> after_skip;
  for (const StampedPose& p : tools::truthAt(sim, run.trajectory))
    if (p.t >= sim.scenario().start_time + secondsToNs(skip_s)) after_skip.push_back(p);
  after_skip.pop_back();
  const std::vector<double> D = tools::cumulativeDistances(after_skip);
  size_t pending = 0;
  for (double x : D) pending += !(D.back() >= x + tools::kRelativeDistancesM.back());
  EXPECT_EQ(scorer.heldPoses(), pending);
  EXPECT_LT(scorer.heldPoses(), run.trajectory.size() * 3 / 4);

  const GinsSeedFigures batch = tools::scoreGinsRun(sim, run, mode, skip_s);
  const GinsSeedFigures streamed = scorer.finish(run);
  if (mode == EstimatorMode::kVins) {
    // The alignment must matter: a GNSS/INS run scored as vins (the scoring depends on the mode alone) aligned over
    // all scored poses differs from the unaligned figure in its last bits at least.
    EXPECT_NE(batch.ate_m, tools::scoreGinsRun(sim, run, EstimatorMode::kGins, skip_s).ate_m);
  }
  // The run must exercise what is compared: outages, relative errors at every distance, the NEES.
  EXPECT_EQ(batch.outages, 3);
  for (double rte : batch.rte_percent) EXPECT_TRUE(std::isfinite(rte));
  EXPECT_FALSE(batch.nees_pos.empty());
  expectSameFigures(batch, streamed);
}

TEST(GinsRunScorer, SameFiguresAsTheBatchScorer) { compareOnRun(twoLaps(), 0.0); }

TEST(GinsRunScorer, SameFiguresAfterASkippedStart) { compareOnRun(twoLaps(), 10.0); }

// Mode vins: ATE and ARE aligned (posyaw) over the scored poses, which wait in a temporary file, not in memory.
TEST(GinsRunScorer, SameAlignedFiguresAsTheBatchScorer) {
  compareOnRun(twoLaps(), 0.0, EstimatorMode::kVins);
  compareOnRun(twoLaps(), 10.0, EstimatorMode::kVins);
}

// ci_gins: no outage, too short for the longer relative distances (NaN in both), every pose held.
TEST(GinsRunScorer, SameFiguresOnCiGins) {
  const sim::Simulator& sim = *test::ciGinsSimulation().sim;
  tools::RunConfig rc = tools::runConfigForDataset(sim.sensors(), std::nullopt);
  tools::applyMode(&rc, "gins", false);
  tools::GinsRunScorer scorer(sim);
  tools::GinsRunOptions options;
  options.observer = &scorer;
  const std::unique_ptr<MeasurementStream> stream = sim.stream();
  tools::GinsRunResult run = tools::runGins(*stream, rc, options);
  const GinsSeedFigures batch = tools::scoreGinsRun(sim, run, EstimatorMode::kGins);
  const GinsSeedFigures streamed = scorer.finish(run);
  EXPECT_EQ(batch.outages, 0);
  EXPECT_TRUE(std::isnan(batch.rte_percent.back()));
  expectSameFigures(batch, streamed);
}

// Mode vins is aligned after the run: on a streamed simulation (runGinsScenarioStreaming) the truth at every pose and
// each optimization's scores are taken as the run goes (the truth answers only near the newest time asked, here a
// 20 s window, shorter than the 95 s run; the newest node can be a few seconds behind the stream) and scoreGinsRun
// scores on them: the figures of scoreGinsRun on the whole simulation, bit for bit.
class TruthTaker final : public tools::GinsRunObserver {
 public:
  explicit TruthTaker(const sim::Simulator& sim) : sim_(sim) {}
  void addPose(const StampedPose& pose) override { truth.push_back(tools::truthPoseAt(sim_, pose.t)); }
  void addOptimization(const OptimizationStats& stats, const NavState& node) override {
    tools::scoreOptimization(stats, node, sim_, std::nullopt, &optimizations);
  }
  std::vector<StampedPose> truth;
  GinsSeedFigures optimizations;

 private:
  const sim::Simulator& sim_;
};

TEST(GinsRunScorer, AlignedScoresFromTheTruthTakenDuringTheRun) {
  const sim::Simulator streamed(
      sim::loadScenario(std::string(GVINS_TEST_DATA_DIR) + "/scenarios/scorer_two_laps.yaml", GVINS_SOURCE_DIR), {},
      sim::SimulatorStorage::kStreamed, 20.0);
  tools::RunConfig rc = tools::runConfigForDataset(streamed.sensors(), std::nullopt);
  tools::applyMode(&rc, "gins", false);
  rc.estimator.compute_covariance = true;  // the NEES series
  TruthTaker taker(streamed);
  tools::GinsRunOptions options;
  options.observer = &taker;
  const std::unique_ptr<MeasurementStream> stream = streamed.stream();
  const tools::GinsRunResult run = tools::runGins(*stream, rc, options);
  for (double skip_s : {0.0, 10.0}) {
    // The whole simulation's truth (the same samples) answers after the run.
    const GinsSeedFigures whole = tools::scoreGinsRun(twoLaps(), run, EstimatorMode::kVins, skip_s);
    const GinsSeedFigures taken =
        tools::scoreGinsRun(streamed, run, EstimatorMode::kVins, skip_s, taker.truth, taker.optimizations);
    EXPECT_EQ(whole.outages, 3);
    EXPECT_FALSE(whole.nees_pos.empty());
    expectSameFigures(whole, taken);
  }
}

// A study averages NEES per epoch over seeds (AneesAccumulator keys on the time). An optimization that served a
// GNSS second at a keyframe node a few ms from it (the fix attached there, GinsEstimator) is keyed by the second, so
// that it meets the other seeds' nodes of that second; the error is still the node's, against the truth at its time.
TEST(ScoreOptimization, NeesOfAFixAttachedToAKeyframeIsKeyedByItsSecond) {
  const sim::Simulator& sim = twoLaps();
  const TimeNs second = sim.scenario().start_time + 30 * kNsPerSecond;
  const TimeNs keyframe = second + 4'000'000;  // 4 ms after it
  const sim::TruthState tr = sim.truth().atTime(keyframe);
  NavState node;
  node.t = keyframe;
  node.p_w_b = tr.p_w + Eigen::Vector3d(0.1, 0.0, 0.0);  // 0.1 m off the truth at the node's own time
  node.q_w_b = tr.q_w_b();
  OptimizationStats st;
  st.t = keyframe;
  st.newest_pose_covariance = Eigen::Matrix<double, 6, 6>::Identity() * 0.01;  // σ 0.1 m, 0.1 rad
  GinsSeedFigures f;
  tools::scoreOptimization(st, node, sim, std::nullopt, &f);  // a keyframe's own optimization: its time
  st.gnss_second = second;
  tools::scoreOptimization(st, node, sim, std::nullopt, &f);  // the same node serving the second
  ASSERT_EQ(f.nees_time_s.size(), 2u);
  EXPECT_EQ(f.nees_time_s[0], tr.time);
  EXPECT_EQ(f.nees_time_s[1], sim.truth().atTime(second).time);
  EXPECT_NEAR(f.nees_time_s[0] - f.nees_time_s[1], 0.004, 1e-9);
  EXPECT_NEAR(f.nees_pos[0], 1.0, 1e-9);  // (0.1 m / 0.1 m)²: the error at the node's time, not the second's
  EXPECT_EQ(f.nees_pos[1], f.nees_pos[0]);
}

TEST(DistancePairFinder, StreamedPairsAreThoseOfTheLinearScan) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.0, 3.0);
  std::bernoulli_distribution stand(0.2);  // plateaus (standing still), where ties must break as the scan does
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> D{0.0};
    for (int k = 1; k < 400; ++k) D.push_back(D.back() + (stand(rng) ? 0.0 : step(rng)));
    for (double d : {5.0, 20.0, 50.0}) {
      tools::DistancePairFinder finder(d, 0.2 * d);
      std::vector<tools::IndexPair> pairs;
      for (size_t k = 0; k < D.size(); ++k) {
        finder.add(D[k], &pairs);
        // Only the starts not yet settled are held: those short of their target, within d of the newest distance.
        if (finder.firstNeeded() < D.size() && finder.firstNeeded() <= k) {
          EXPECT_LT(D[k], D[finder.firstNeeded()] + d);
        }
      }
      finder.finish(&pairs);
      EXPECT_EQ(pairs, tools::findDistancePairsBruteForce(D, d, 0.2 * d)) << "trial " << trial << " d " << d;
    }
  }
}

}  // namespace
}  // namespace gvins
