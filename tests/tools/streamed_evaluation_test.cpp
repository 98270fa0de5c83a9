// The evaluation made as the poses come (streamed_evaluation.h) against evaluateTrajectories on the whole
// trajectory: the same numbers to the last bit (compared through formatEvalJson, which prints every statistic with
// 17 significant digits), on hand-made trajectories and on a simulated run scored by GinsRunScorer; and the
// in-place statistics against computeStatistics.
#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/eval_report.h"
#include "gvins/tools/gins_run_scorer.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/run_config.h"
#include "gvins/tools/streamed_evaluation.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins {
namespace {

void expectSameStatistics(const tools::ErrorStatistics& a, const tools::ErrorStatistics& b) {
  EXPECT_EQ(a.n, b.n);
  EXPECT_EQ(a.rmse, b.rmse);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.median, b.median);
  EXPECT_EQ(a.std, b.std);
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
  EXPECT_EQ(a.sse, b.sse);
}

TEST(ErrorStatistics, InPlaceIsComputeStatistics) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(1.5, 2.0);
  for (size_t n : {0u, 1u, 2u, 3u, 10u, 11u, 1000u, 1001u}) {
    std::vector<double> v;
    for (size_t k = 0; k < n; ++k) v.push_back(k % 7 == 3 && k > 0 ? v[k - 1] : noise(rng));  // with repeats
    std::deque<double> d(v.begin(), v.end());
    const tools::ErrorStatistics in_place = tools::computeStatisticsInPlace(d);
    expectSameStatistics(tools::computeStatistics(v), in_place);
    EXPECT_TRUE(std::is_sorted(d.begin(), d.end()));
    EXPECT_EQ(d.size(), n);
  }
}

// A wandering truth path with stops (distance plateaus) and an estimate off it by noise that grows in the outages.
struct Trajectories {
  std::vector<StampedPose> truth, est;
};

Trajectories wander(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::bernoulli_distribution stand(0.1);
  Trajectories t;
  Eigen::Vector3d p(10.0, -4.0, 2.0);
  double yaw = 0.3;
  for (size_t k = 0; k < n; ++k) {
    const TimeNs time = 1'000'000'000'000 + static_cast<TimeNs>(k) * 50'000'000;
    if (!stand(rng)) {
      yaw += 0.05 * noise(rng);
      p += Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.02 * noise(rng)) * 0.6;
    }
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.02 * noise(rng), Eigen::Vector3d::UnitX()));
    t.truth.push_back({time, p, q});
    const double s = (k / 200) % 2 == 1 ? 0.5 : 0.05;
    const Eigen::Vector3d dp(s * noise(rng), s * noise(rng), s * noise(rng));
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(0.01 * noise(rng), Eigen::Vector3d(noise(rng), 1.0, 0.2).normalized()));
    t.est.push_back({time, p + dp, (q * dq).normalized()});
  }
  return t;
}

// Feeds the poses one at a time, the pairs in the order relativeErrors finds them and the outage drift.
tools::EvalResult streamed(const Trajectories& t, const tools::EvalOptions& options) {
  tools::StreamedEvaluation e(options.relative.distances_m);
  for (size_t k = 0; k < t.truth.size(); ++k) e.addPose(t.truth[k], t.est[k]);
  const std::vector<double> D = tools::cumulativeDistances(t.truth);
  const std::vector<double> distances = e.distances();
  size_t pairs = 0;
  for (size_t k = 0; k < distances.size(); ++k) {
    const double d = distances[k];
    for (const tools::IndexPair& pr : tools::findDistancePairs(D, d, options.relative.max_diff_ratio * d)) {
      e.addPair(k, tools::relativePairError(t.truth[pr.i], t.truth[pr.j], t.est[pr.i], t.est[pr.j], 1.0, d));
      ++pairs;
    }
  }
  EXPECT_EQ(e.heldValues(), 7 * t.truth.size() + 2 * pairs);  // the errors, nothing else
  e.setOutages(tools::outageDrift(t.truth, t.est, options.outages));
  return e.finish();
}

TEST(StreamedEvaluation, IsEvaluateTrajectoriesOnHandMadeTrajectories) {
  for (size_t n : {1000u, 1001u, 2u}) {
    const Trajectories t = wander(n, static_cast<unsigned>(n));
    tools::EvalOptions options;
    // 20 m and 50 m with many pairs; 1 m with ties on the plateaus; 100 km without a pair (zero statistics).
    options.relative.distances_m = {1.0, 20.0, 50.0, 100'000.0};
    if (n > 500) options.outages = {{t.truth[210].t, 3'000'000'000}, {t.truth[650].t, 7'500'000'000}};
    const tools::EvalResult whole = tools::evaluateTrajectories(t.truth, t.est, options);
    const tools::EvalResult stream = streamed(t, options);
    EXPECT_EQ(tools::formatEvalJson(stream), tools::formatEvalJson(whole)) << n << " poses";
    EXPECT_EQ(tools::formatEvalTable(stream), tools::formatEvalTable(whole)) << n << " poses";
    if (n > 500) {
      EXPECT_GT(whole.relative[1].pairs.size(), 100u);
      EXPECT_EQ(stream.relative[1].rte_percent.n, whole.relative[1].pairs.size());
      EXPECT_EQ(whole.outages.outages.size(), 2u);
    }
    EXPECT_TRUE(whole.relative[3].pairs.empty());
  }
}

TEST(StreamedEvaluation, FewerThanTwoPosesIsTheSameError) {
  const Trajectories t = wander(1, 1);
  tools::StreamedEvaluation e;
  e.addPose(t.truth[0], t.est[0]);
  std::string whole_error, streamed_error;
  try {
    tools::evaluateTrajectories(t.truth, t.est);
  } catch (const InputError& x) {
    whole_error = x.what();
  }
  try {
    e.finish();
  } catch (const InputError& x) {
    streamed_error = x.what();
  }
  EXPECT_FALSE(whole_error.empty());
  EXPECT_EQ(streamed_error, whole_error);
}

// Two laps with GNSS outages (tests/data/scenarios/scorer_two_laps.yaml), run with the records kept and the scorer
// feeding the table: the table is the evaluation of `gvins scenario` on the kept trajectory, and it held the errors
// only (7 per pose, 2 per pair and distance).
TEST(StreamedEvaluation, ScorerTableIsTheScenarioEvaluation) {
  const sim::Simulator sim(
      sim::loadScenario(std::string(GVINS_TEST_DATA_DIR) + "/scenarios/scorer_two_laps.yaml", GVINS_SOURCE_DIR));
  tools::RunConfig rc = tools::runConfigForDataset(sim.sensors(), std::nullopt);
  tools::applyMode(&rc, "gins", false);
  tools::GinsRunScorer scorer(sim);
  tools::StreamedEvaluation table;
  scorer.recordTableInto(&table);
  tools::GinsRunOptions options;
  options.observer = &scorer;
  const std::unique_ptr<MeasurementStream> stream = sim.stream();
  tools::GinsRunResult run = tools::runGins(*stream, rc, options);
  const std::vector<StampedPose> est = run.trajectory;
  ASSERT_GT(est.size(), 1000u);
  scorer.finish(std::move(run));

  const tools::EvalResult whole =
      tools::evaluateTrajectories(tools::truthAt(sim, est), est, tools::scenarioEvalOptions(sim, est));
  size_t pairs = 0;
  for (const tools::RelativeErrorAtDistance& rel : whole.relative) {
    EXPECT_FALSE(rel.pairs.empty()) << rel.distance_m;  // every distance exercised
    pairs += rel.pairs.size();
  }
  EXPECT_EQ(whole.outages.outages.size(), 3u);
  EXPECT_EQ(table.heldValues(), 7 * est.size() + 2 * pairs);
  const tools::EvalResult made = table.finish();
  EXPECT_EQ(tools::formatEvalJson(made), tools::formatEvalJson(whole));
  EXPECT_EQ(tools::formatEvalTable(made), tools::formatEvalTable(whole));
  EXPECT_EQ(table.heldValues(), 0u);
}

}  // namespace
}  // namespace gvins
