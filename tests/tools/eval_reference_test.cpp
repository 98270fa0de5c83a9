// Cross-check of evaluateTrajectories against an independent, straightforward O(N²) re-implementation of
// the published definitions (evo core/sync.py, core/geometry.py, core/metrics.py; rpg_trajectory_evaluation
// compute_relative_error / compute_comparison_indices_length), written on a different code path:
// times as double seconds, Horn's closed-form quaternion instead of the SVD for the rotation, 4×4
// homogeneous matrices with a general inverse, and acos-free atan2 angles from rotation matrices.
// The two agree to 1e-9 relative (asserted).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "gvins/common/rotation.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {
namespace {

// ---------------------------------------------------------------- reference implementation
struct RefPair {
  std::size_t gt, est;
};

// evo associate_trajectories: for every stamp of the shorter trajectory, argmin over the longer one.
std::vector<RefPair> refAssociate(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                                  double max_diff) {
  std::vector<RefPair> out;
  const bool est_longer = est.size() > gt.size();
  const auto& shorter = est_longer ? gt : est;
  const auto& longer = est_longer ? est : gt;
  for (std::size_t s = 0; s < shorter.size(); ++s) {
    const double ts = static_cast<double>(shorter[s].t) * 1e-9;
    std::size_t best = 0;
    double best_dt = 1e300;
    for (std::size_t l = 0; l < longer.size(); ++l) {
      const double dt = std::fabs(static_cast<double>(longer[l].t) * 1e-9 - ts);
      if (dt < best_dt) {
        best_dt = dt;
        best = l;
      }
    }
    if (best_dt <= max_diff) out.push_back(est_longer ? RefPair{s, best} : RefPair{best, s});
  }
  return out;
}

Eigen::Matrix4d homogeneous(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = t;
  return T;
}

// Rotation angle from a rotation matrix without acos: atan2(|vee(R − Rᵀ)|/2, (tr R − 1)/2).
double refAngle(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * v.norm(), 0.5 * (R.trace() - 1.0));
}

// Horn (JOSA A 4(4), 1987) closed-form rotation of the centred est points onto the centred truth points,
// Umeyama's scale c = Σ yᵀ R x / Σ |x|².
void refAlign(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& y, bool with_scale,
              Eigen::Matrix3d& R, Eigen::Vector3d& t, double& c) {
  Eigen::Vector3d mx = Eigen::Vector3d::Zero(), my = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(y.size());
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < x.size(); ++k) S += (x[k] - mx) * (y[k] - my).transpose();
  const double Sxx = S(0, 0), Sxy = S(0, 1), Sxz = S(0, 2), Syx = S(1, 0), Syy = S(1, 1), Syz = S(1, 2), Szx = S(2, 0),
               Szy = S(2, 1), Szz = S(2, 2);
  Eigen::Matrix4d N;
  N << Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx,  //
      Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz,   //
      Szx - Sxz, Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy,  //
      Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(N);
  const Eigen::Vector4d q = es.eigenvectors().col(3);  // largest eigenvalue last
  R = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
  c = 1.0;
  if (with_scale) {
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      num += (y[k] - my).dot(R * (x[k] - mx));
      den += (x[k] - mx).squaredNorm();
    }
    c = num / den;
  }
  t = my - c * R * mx;
}

struct RefStats {
  double rmse = 0, mean = 0, median = 0, max = 0;
  std::size_t n = 0;
};
RefStats refStats(std::vector<double> e) {
  RefStats s;
  s.n = e.size();
  if (e.empty()) return s;
  double sum = 0, sq = 0;
  for (double v : e) {
    sum += v;
    sq += v * v;
  }
  s.mean = sum / e.size();
  s.rmse = std::sqrt(sq / e.size());
  std::sort(e.begin(), e.end());
  s.max = e.back();
  s.median = e.size() % 2 ? e[e.size() / 2] : 0.5 * (e[e.size() / 2 - 1] + e[e.size() / 2]);
  return s;
}

struct RefRelative {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  RefStats rte, rre;
};

struct RefResult {
  std::size_t n_matched = 0;
  RefStats ate, are;
  std::vector<RefRelative> rel;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> evo_pairs;  // evo --all_pairs form
  std::vector<RefRelative> evo_consecutive;                                 // evo default RPE
};

RefResult reference(const std::vector<StampedPose>& gt_all, const std::vector<StampedPose>& est_all, AlignmentMode mode,
                    const std::vector<double>& distances) {
  RefResult r;
  const auto pairs = refAssociate(gt_all, est_all, 0.01);
  r.n_matched = pairs.size();
  std::vector<Eigen::Matrix4d> G, P;
  std::vector<Eigen::Vector3d> x, y;
  for (const RefPair& p : pairs) {
    G.push_back(homogeneous(gt_all[p.gt].q.toRotationMatrix(), gt_all[p.gt].p));
    P.push_back(homogeneous(est_all[p.est].q.toRotationMatrix(), est_all[p.est].p));
    x.push_back(est_all[p.est].p);
    y.push_back(gt_all[p.gt].p);
  }
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double c = 1.0;
  if (mode == AlignmentMode::kSe3 || mode == AlignmentMode::kSim3)
    refAlign(x, y, mode == AlignmentMode::kSim3, R, t, c);
  std::vector<double> ate, are;
  std::vector<Eigen::Vector3d> aligned;
  for (std::size_t k = 0; k < G.size(); ++k) {
    Eigen::Matrix4d Pk = P[k];
    Pk.topRightCorner<3, 1>() *= c;
    const Eigen::Matrix4d Pa = homogeneous(R, t) * Pk;
    aligned.push_back(Pa.topRightCorner<3, 1>());
    const Eigen::Matrix4d E = Pa.inverse() * G[k];  // evo APE: E = P⁻¹ Q
    ate.push_back((Pa.topRightCorner<3, 1>() - G[k].topRightCorner<3, 1>()).norm());
    are.push_back(refAngle(E.topLeftCorner<3, 3>()) * kRadToDeg);
  }
  r.ate = refStats(ate);
  r.are = refStats(are);
  std::vector<double> D(G.size(), 0.0);
  for (std::size_t k = 1; k < G.size(); ++k) {
    D[k] = D[k - 1] + (G[k].topRightCorner<3, 1>() - G[k - 1].topRightCorner<3, 1>()).norm();
  }
  for (double d : distances) {
    RefRelative rel;
    std::vector<std::pair<std::size_t, std::size_t>> evo;
    std::vector<double> rte, rre;
    for (std::size_t i = 0; i < D.size(); ++i) {
      // rpg compute_comparison_indices_length.
      double err = 0.2 * d;
      long best = -1;
      for (std::size_t j = i; j < D.size(); ++j) {
        if (std::fabs(D[j] - (D[i] + d)) < err) {
          err = std::fabs(D[j] - (D[i] + d));
          best = static_cast<long>(j);
        }
      }
      if (best >= 0) rel.pairs.emplace_back(i, static_cast<std::size_t>(best));
      // evo filters.id_pairs_from_delta, all_pairs, path from the reference: j = i+1+argmin, <= tol.
      double e2 = 1e300;
      long b2 = -1;
      for (std::size_t j = i + 1; j < D.size(); ++j) {
        const double e = std::fabs((D[j] - D[i]) - d);
        if (e < e2) {
          e2 = e;
          b2 = static_cast<long>(j);
        }
      }
      if (b2 >= 0 && e2 <= 0.2 * d) evo.emplace_back(i, static_cast<std::size_t>(b2));
    }
    if (rel.pairs.size() < 2) rel.pairs.clear();
    for (const auto& [i, j] : rel.pairs) {
      const Eigen::Matrix4d dQ = G[i].inverse() * G[j];
      Eigen::Matrix4d dP = P[i].inverse() * P[j];
      dP.topRightCorner<3, 1>() *= c;
      const Eigen::Matrix4d E = dQ.inverse() * dP;
      rte.push_back(E.topRightCorner<3, 1>().norm() / d * 100.0);
      rre.push_back(refAngle(E.topLeftCorner<3, 3>()) * kRadToDeg);
    }
    rel.rte = refStats(rte);
    rel.rre = refStats(rre);
    r.rel.push_back(rel);
    r.evo_pairs.push_back(evo);
    // evo default -u m: ids where the path along the aligned estimate since the last id reaches d.
    RefRelative cons;
    std::vector<std::size_t> ids;
    double path = 0.0;
    for (std::size_t k = 0; k < aligned.size(); ++k) {
      if (k > 0) path += (aligned[k] - aligned[k - 1]).norm();
      if (path >= d) {
        ids.push_back(k);
        path = 0.0;
      }
    }
    std::vector<double> crte, crre;
    for (std::size_t k = 0; k + 1 < ids.size(); ++k) {
      cons.pairs.emplace_back(ids[k], ids[k + 1]);
      Eigen::Matrix4d Pi = P[ids[k]], Pj = P[ids[k + 1]];
      Pi.topRightCorner<3, 1>() *= c;
      Pj.topRightCorner<3, 1>() *= c;
      const Eigen::Matrix4d E = (G[ids[k]].inverse() * G[ids[k + 1]]).inverse() *
                                ((homogeneous(R, t) * Pi).inverse() * (homogeneous(R, t) * Pj));
      crte.push_back(E.topRightCorner<3, 1>().norm() / d * 100.0);
      crre.push_back(refAngle(E.topLeftCorner<3, 3>()) * kRadToDeg);
    }
    cons.rte = refStats(crte);
    cons.rre = refStats(crre);
    r.evo_consecutive.push_back(cons);
  }
  return r;
}

// ---------------------------------------------------------------- random test trajectories
std::vector<StampedPose> randomTruth(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<StampedPose> out;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v(4.0, 1.0, 0.0);
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int k = 0; k < n; ++k) {
    StampedPose s;
    s.t = fromWeekSow(0, 1000.0) + static_cast<TimeNs>(k) * 100'000'000;
    s.p = p;
    s.q = q;
    out.push_back(s);
    // Every 7th step is stationary (a distance plateau), otherwise a smooth random walk.
    if (k % 7 != 3) {
      v += 0.3 * Eigen::Vector3d(nd(rng), nd(rng), 0.2 * nd(rng));
      p += 0.1 * v;
    }
    q = (q * quatExp(Eigen::Vector3d(0.02 * nd(rng), 0.02 * nd(rng), 0.1 * nd(rng)))).normalized();
  }
  return out;
}

std::vector<StampedPose> randomEstimate(std::mt19937_64& rng, const std::vector<StampedPose>& truth, double scale) {
  std::normal_distribution<double> nd(0.0, 1.0);
  std::uniform_int_distribution<int> jitter_us(-4000, 4000);
  const Eigen::Matrix3d R_off = so3Exp(Eigen::Vector3d(0.05, -0.03, 0.8));
  const Eigen::Vector3d t_off(12.0, -7.0, 2.0);
  std::vector<StampedPose> est;
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();
  Eigen::Vector3d rot_drift = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < truth.size(); ++k) {
    drift += 0.02 * Eigen::Vector3d(nd(rng), nd(rng), nd(rng));
    rot_drift += 0.001 * Eigen::Vector3d(nd(rng), nd(rng), nd(rng));
    if (k > truth.size() / 3 && k < truth.size() / 3 + 25) continue;  // a 2.5 s hole
    if (k % 11 == 5) continue;                                        // and scattered drop-outs
    StampedPose e;
    e.t = truth[k].t + 1000 * jitter_us(rng);
    e.p = R_off * ((truth[k].p + drift) / scale) + t_off;
    e.q = (Eigen::Quaterniond(R_off) * truth[k].q * quatExp(rot_drift)).normalized();
    est.push_back(e);
  }
  return est;
}

double relDiff(double a, double b) { return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-12}); }

void compareAll(const EvalResult& got, const RefResult& ref, double& worst) {
  ASSERT_EQ(got.n_matched, ref.n_matched);
  const auto cmp = [&](const ErrorStatistics& s, const RefStats& r) {
    ASSERT_EQ(s.n, r.n);
    for (const auto& [a, b] : {std::pair{s.rmse, r.rmse}, {s.mean, r.mean}, {s.median, r.median}, {s.max, r.max}}) {
      worst = std::max(worst, relDiff(a, b));
      EXPECT_LE(relDiff(a, b), 1e-9) << a << " vs " << b;
    }
  };
  cmp(got.ate_m, ref.ate);
  cmp(got.are_deg, ref.are);
  ASSERT_EQ(got.relative.size(), ref.rel.size());
  for (std::size_t k = 0; k < ref.rel.size(); ++k) {
    ASSERT_EQ(got.relative[k].pairs.size(), ref.rel[k].pairs.size());
    for (std::size_t p = 0; p < ref.rel[k].pairs.size(); ++p) {
      ASSERT_EQ(got.relative[k].pairs[p].i, ref.rel[k].pairs[p].first);
      ASSERT_EQ(got.relative[k].pairs[p].j, ref.rel[k].pairs[p].second);
    }
    // The evo --all_pairs --pairs_from_reference -t 0.2 formula selects the same pairs here.
    ASSERT_EQ(ref.evo_pairs[k].size(), got.relative[k].pairs.size());
    cmp(got.relative[k].rte_percent, ref.rel[k].rte);
    cmp(got.relative[k].rre_deg, ref.rel[k].rre);
    const RelativeErrorAtDistance& c = got.relative_evo_consecutive.at(k);
    ASSERT_EQ(c.pairs.size(), ref.evo_consecutive[k].pairs.size());
    for (std::size_t p = 0; p < c.pairs.size(); ++p) {
      ASSERT_EQ(c.pairs[p].i, ref.evo_consecutive[k].pairs[p].first);
      ASSERT_EQ(c.pairs[p].j, ref.evo_consecutive[k].pairs[p].second);
    }
    cmp(c.rte_percent, ref.evo_consecutive[k].rte);
    cmp(c.rre_deg, ref.evo_consecutive[k].rre);
  }
}

TEST(EvalReference, AgreesWithIndependentImplementationOnRandomTrajectories) {
  std::mt19937_64 rng(7);
  double worst = 0.0;
  const std::vector<double> distances = {10.0, 25.0, 50.0};
  for (int trial = 0; trial < 6; ++trial) {
    const auto truth = randomTruth(rng, 300 + 40 * trial);
    for (AlignmentMode mode : {AlignmentMode::kNone, AlignmentMode::kSe3, AlignmentMode::kSim3}) {
      const double scale = mode == AlignmentMode::kSim3 ? 1.05 : 1.0;
      const auto est = randomEstimate(rng, truth, scale);
      EvalOptions opt;
      opt.alignment = mode;
      opt.relative.distances_m = distances;
      opt.evo_consecutive = true;
      const EvalResult got = evaluateTrajectories(truth, est, opt);
      const RefResult ref = reference(truth, est, mode, distances);
      ASSERT_GT(ref.rel[2].pairs.size(), 50u);
      compareAll(got, ref, worst);
    }
  }
  std::printf("worst relative difference to the reference implementation: %.3g\n", worst);
}

TEST(EvalReference, RotationAnglesAccurateNearZeroAndPi) {
  StampedPose a, b;
  std::vector<StampedPose> ta{a}, tb{b};
  for (double angle : {1e-9, 1e-5, 0.3, kPi - 1e-6, kPi - 1e-9}) {
    tb[0].q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d(1, -2, 0.5).normalized()));
    const double got = rotationErrorsDeg(ta, tb)[0] * kDegToRad;
    EXPECT_NEAR(got, angle, 1e-15 + 1e-12 * angle) << angle;
  }
}

}  // namespace
}  // namespace gvins::tools
