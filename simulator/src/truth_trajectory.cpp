#include "gvins/simulator/truth_trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/random_stream.h"
#include "route_profile.h"

namespace gvins::sim {

namespace {
// ODE state: map north X = (φ−φ0)·M0 and east Y = (λ−λ0)·N0·cosφ0 (metre-scaled geodetic offsets, so that
// absolute tolerances are in metres and offsets keep full double precision), heading ψ from north, horizontal
// distance s, and the driver's speed v, acceleration a, curvature κ and curvature rate κ̇.
constexpr int kStates = 8;
enum { kX = 0, kY, kPsi, kS, kV, kA, kK, kKd };

struct Basics {
  double lat, lon, h, h_dot, psi, s, v, a, kappa;
  double pitch, roll, pitch_dot, roll_dot;
  double lat_dot, lon_dot, psi_dot;
};
}  // namespace

struct TruthTrajectory::Model {
  Scenario sc;
  RouteConfig::Kind kind = RouteConfig::Kind::kSegments;
  detail::SegmentPlan plan;
  detail::Terrain terrain{TerrainConfig{}};
  detail::Polyline path;
  double path_end = 0.0;                        // driver: arc parameter where it must stop
  std::vector<double> rec_t, rec_sigma, rec_v;  // replay schedule (s since start, m, m/s)
  size_t hint = 0;                              // polyline search hint, updated between CVODE outputs only
  double lat0 = 0, lon0 = 0, h0 = 0, m0 = 1, n0c = 1;
  double vib_phase[3] = {0, 0, 0};

  double lat(double x) const { return lat0 + x / m0; }
  double lon(double y) const { return lon0 + y / n0c; }

  double replaySchedule(double t, double* sigma) const {
    if (rec_t.empty()) return 0.0;
    if (t <= rec_t.front()) {
      *sigma = rec_sigma.front();
      return 0.0;
    }
    if (t >= rec_t.back()) {
      *sigma = rec_sigma.back();
      return 0.0;
    }
    const size_t i = static_cast<size_t>(std::upper_bound(rec_t.begin(), rec_t.end(), t) - rec_t.begin()) - 1;
    const double w = (t - rec_t[i]) / (rec_t[i + 1] - rec_t[i]);
    *sigma = rec_sigma[i] + w * (rec_sigma[i + 1] - rec_sigma[i]);
    return rec_v[i] + w * (rec_v[i + 1] - rec_v[i]);
  }

  Basics basics(double t, const double* y) const {
    Basics b{};
    b.lat = lat(y[kX]);
    b.lon = lon(y[kY]);
    b.psi = y[kPsi];
    b.s = y[kS];
    if (kind == RouteConfig::Kind::kSegments) {
      b.v = plan.speed.value(t);
      b.a = plan.speed.derivative(t);
      b.kappa = plan.curvature.value(b.s);
    } else {
      b.v = y[kV];
      b.a = y[kA];
      b.kappa = y[kK];
    }
    const double half = sc.vehicle.wheelbase / 2.0;
    double zlf, zrf, zlr, zrr, dlf, drf, dlr, drr;
    terrain.heights(b.s + half, &zlf, &zrf, &dlf, &drf);
    terrain.heights(b.s - half, &zlr, &zrr, &dlr, &drr);
    const double zf = 0.5 * (zlf + zrf), zr = 0.5 * (zlr + zrr), zl = 0.5 * (zlf + zlr), zrt = 0.5 * (zrf + zrr);
    const double dzf = 0.5 * (dlf + drf), dzr = 0.5 * (dlr + drr), dzl = 0.5 * (dlf + dlr), dzrt = 0.5 * (drf + drr);
    const double L = sc.vehicle.wheelbase, W = sc.vehicle.track;
    const double tp = (zf - zr) / L, tr = (zl - zrt) / W;
    b.pitch = std::atan(tp);
    b.roll = std::atan(tr);
    b.pitch_dot = b.v * (dzf - dzr) / L / (1.0 + tp * tp);
    b.roll_dot = b.v * (dzl - dzrt) / W / (1.0 + tr * tr);
    double zv = 0.0, zv_dot = 0.0;
    const double amp = sc.terrain.vibration_amplitude;
    if (amp > 0.0) {
      // Vertical vibration that fades in with speed (m(v) = v²/(v² + 0.25)), zero at rest.
      const double m = b.v * b.v / (b.v * b.v + 0.25);
      const double m_dot = 2.0 * b.v * 0.25 / ((b.v * b.v + 0.25) * (b.v * b.v + 0.25)) * b.a;
      const double f[3] = {0.7, 1.0, 1.45}, c[3] = {0.5, 1.0, 0.35};
      double sum = 0.0, sum_dot = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double w = 2.0 * kPi * sc.terrain.vibration_frequency * f[i];
        sum += c[i] * std::sin(w * t + vib_phase[i]);
        sum_dot += c[i] * w * std::cos(w * t + vib_phase[i]);
      }
      zv = amp * m * sum;
      zv_dot = amp * (m_dot * sum + m * sum_dot);
    }
    b.h = h0 + 0.5 * (zf + zr) + zv;
    b.h_dot = b.v * 0.5 * (dzf + dzr) + zv_dot;
    const double vn = b.v * std::cos(b.psi), ve = b.v * std::sin(b.psi);
    b.lat_dot = vn / (meridianRadius(b.lat) + b.h);
    b.lon_dot = ve / ((primeVerticalRadius(b.lat) + b.h) * std::cos(b.lat));
    // Geodesic curvature κ plus the turning of north along the path (λ̇ sin φ): κ = 0 is a geodesic.
    b.psi_dot = b.v * b.kappa + b.lon_dot * std::sin(b.lat);
    return b;
  }

  void rhs(double t, const double* y, double* dy) const {
    const Basics b = basics(t, y);
    dy[kX] = b.lat_dot * m0;
    dy[kY] = b.lon_dot * n0c;
    dy[kPsi] = b.psi_dot;
    dy[kS] = b.v;
    for (int i = kV; i < kStates; ++i) dy[i] = 0.0;
    if (kind == RouteConfig::Kind::kSegments) return;
    const RouteLimits& lim = sc.route.limits;
    // Pure pursuit (Coulter 1992): steer onto the arc through the lookahead point on the path.
    const Eigen::Vector2d p(y[kX], y[kY]);
    size_t hint_copy = hint;
    const double sigma = path.project(p, &hint_copy);
    const double ld = std::max(sc.route.lookahead_min, b.v * sc.route.lookahead_time);
    const Eigen::Vector2d d = path.pointAt(sigma + ld) - p;
    const double alpha = wrapToPi(std::atan2(d.y(), d.x()) - b.psi);
    const double kappa_max = 0.5;
    const double kappa_cmd = kappa_max * std::tanh(2.0 * std::sin(alpha) / std::max(d.norm(), 0.1) / kappa_max);
    const double wk = 2.0 * kPi * 0.8;
    dy[kK] = y[kKd];
    dy[kKd] = wk * wk * (kappa_cmd - y[kK]) - 2.0 * wk * y[kKd];
    // Speed command: cruise or the recorded schedule, limited in curves and braking to the end of the path.
    double v_cmd = 0.0;
    if (t >= sc.route.static_start) {
      double end = path_end;
      if (kind == RouteConfig::Kind::kWaypoints) {
        v_cmd = sc.route.cruise_speed;
      } else {
        double sigma_rec = 0.0;
        const double v_rec = replaySchedule(t, &sigma_rec);
        // Progress feedback keeps the replay on the recorded timing, bounded so speeds stay realistic.
        v_cmd = std::clamp(v_rec + 0.3 * (sigma_rec - sigma), 0.0, 1.1 * v_rec + 0.5);
      }
      const double kap = std::max({std::abs(y[kK]), std::abs(kappa_cmd), 1e-6});
      v_cmd = std::min({v_cmd, std::sqrt(lim.max_lateral_accel / kap), lim.max_yaw_rate / kap,
                        std::sqrt(lim.max_accel * std::max(0.0, end - sigma))});
    }
    constexpr double kTauV = 1.0, kTauA = 0.2;  // overdamped: no speed overshoot below zero
    const double a_des = lim.max_accel * std::tanh((v_cmd - y[kV]) / (lim.max_accel * kTauV));
    dy[kV] = y[kA];
    dy[kA] = lim.max_jerk * std::tanh((a_des - y[kA]) / (lim.max_jerk * kTauA));
  }
};

namespace {
int cvodeRhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  static_cast<const TruthTrajectory::Model*>(user)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

std::string resolveReplayFile(const std::string& given) {
  if (std::filesystem::exists(given)) return given;
  if (const char* dir = std::getenv("GVINS_DATA_DIR")) {
    const std::filesystem::path p = std::filesystem::path(dir) / std::filesystem::path(given).filename();
    if (std::filesystem::exists(p)) return p.string();
  }
  return "";
}

// Reads an i2Nav .pos file (SOW lat lon h ...) into map coordinates relative to the model's origin.
void loadReplay(TruthTrajectory::Model& m) {
  const std::string file = resolveReplayFile(m.sc.route.replay_file);
  if (file.empty()) {
    throw InputError(m.sc.file, m.sc.lineOf("route.file"), "route.file",
                     "replay file not found: " + m.sc.route.replay_file + " (or set GVINS_DATA_DIR)");
  }
  std::ifstream in(file);
  std::vector<double> t;
  std::vector<Eigen::Vector2d> xy;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    double sow, lat, lon, h;
    if (!(ls >> sow)) continue;
    if (!(ls >> lat >> lon >> h)) throw InputError(file, line_no, "", "expected SOW lat lon h");
    if (!t.empty() && sow <= t.back()) throw InputError(file, line_no, "", "time not increasing");
    t.push_back(sow);
    xy.emplace_back((lat * kDegToRad - m.lat0) * m.m0, (lon * kDegToRad - m.lon0) * m.n0c);
  }
  if (t.size() < 10) throw InputError(file, 0, "", "fewer than 10 epochs");
  const double t0 = t.front();
  const double max_t = m.sc.route.replay_max_duration > 0 ? m.sc.route.replay_max_duration : 1e300;
  // Smoothed track (±2 epochs moving average), decimated to points at least min_spacing apart.
  std::vector<Eigen::Vector2d> smooth(xy.size());
  for (size_t i = 0; i < xy.size(); ++i) {
    Eigen::Vector2d acc = Eigen::Vector2d::Zero();
    int n = 0;
    for (int k = -2; k <= 2; ++k) {
      const long j = static_cast<long>(i) + k;
      if (j < 0 || j >= static_cast<long>(xy.size())) continue;
      acc += xy[j];
      ++n;
    }
    smooth[i] = acc / n;
  }
  std::vector<Eigen::Vector2d> kept{smooth.front()};
  size_t last_used = 0;
  for (size_t i = 1; i < smooth.size() && t[i] - t0 <= max_t; ++i) {
    if ((smooth[i] - kept.back()).norm() >= m.sc.route.replay_min_spacing) kept.push_back(smooth[i]);
    last_used = i;
  }
  if (kept.size() < 3) throw InputError(file, 0, "", "the recorded track does not move");
  m.path = detail::Polyline(kept);
  // Schedule: recorded progress along the polyline and its speed; the recording starts when the static start ends
  // (recorded SOW = scenario SOW + static_start when start_time.sow_s is set to the first epoch - static_start).
  size_t hint = 0;
  for (size_t i = 0; i <= last_used; ++i) {
    m.rec_t.push_back(t[i] - t0 + m.sc.route.static_start);
    m.rec_sigma.push_back(std::max(m.rec_sigma.empty() ? 0.0 : m.rec_sigma.back(), m.path.project(smooth[i], &hint)));
  }
  m.rec_v.assign(m.rec_t.size(), 0.0);
  for (size_t i = 0; i + 1 < m.rec_t.size(); ++i) {
    m.rec_v[i] = (m.rec_sigma[i + 1] - m.rec_sigma[i]) / (m.rec_t[i + 1] - m.rec_t[i]);
  }
  m.path_end = m.rec_sigma.back();
}
}  // namespace

namespace {
// Cubic Hermite between grid samples 0 and 1 (h apart) with their exact derivatives, at u in [0, 1]:
// error ~ h⁴/384 · y⁽⁴⁾.
void hermite(const double* y0, const double* y1, const double* d0, const double* d1, double h, double u, double* y) {
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u), h01 = u * u * (3 - 2 * u),
               h11 = u * u * (u - 1);
  for (int k = 0; k < kStates; ++k) y[k] = h00 * y0[k] + h10 * h * d0[k] + h01 * y1[k] + h11 * h * d1[k];
}
}  // namespace

// The grid, one sample at a time: sample k at t = k·h, CVODE run to it (CV_NORMAL), the right-hand side there, the
// driver's end detected (a stop at the end of the path, then static_end). Two integrators of one model give the
// same samples: the model's only state, the polyline hint, restarts with each.
class TruthTrajectory::Integrator {
 public:
  Integrator(Model& m, const double* y0, double h, long max_samples, double end_time)
      : m_(m), h_(h), max_samples_(max_samples), end_time_(end_time) {
    m_.hint = 0;
    GVINS_ASSERT(SUNContext_Create(nullptr, &ctx_) == 0, "SUNContext_Create");
    y_ = N_VNew_Serial(kStates, ctx_);
    atol_ = N_VNew_Serial(kStates, ctx_);
    double* yp = N_VGetArrayPointer(y_);
    double* ap = N_VGetArrayPointer(atol_);
    const double tol[kStates] = {1e-10, 1e-10, 1e-13, 1e-10, 1e-11, 1e-11, 1e-13, 1e-13};
    for (int i = 0; i < kStates; ++i) {
      yp[i] = y0[i];
      ap[i] = tol[i];
    }
    cv_ = CVodeCreate(CV_ADAMS, ctx_);
    GVINS_ASSERT(cv_ != nullptr, "CVodeCreate");
    GVINS_ASSERT(CVodeInit(cv_, cvodeRhs, 0.0, y_) == CV_SUCCESS, "CVodeInit");
    GVINS_ASSERT(CVodeSVtolerances(cv_, 1e-12, atol_) == CV_SUCCESS, "CVodeSVtolerances");
    CVodeSetUserData(cv_, &m_);
    CVodeSetMaxNumSteps(cv_, 1000000);
    CVodeSetMaxStep(cv_, 0.05);  // never step over a short speed bump or ramp
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    CVodeSetNonlinearSolver(cv_, nls_);
  }
  ~Integrator() {
    CVodeFree(&cv_);
    SUNNonlinSolFree(nls_);
    N_VDestroy(y_);
    N_VDestroy(atol_);
    SUNContext_Free(&ctx_);
  }
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// The next sample (kStates values and derivatives); false once the route has ended.
  bool next(double* y, double* dy) {
    if (done_ || k_ >= max_samples_) return false;
    const long k = k_++;
    const double tk = k * h_;
    double* yp = N_VGetArrayPointer(y_);
    if (k > 0) {
      double tret = 0.0;
      const int flag = CVode(cv_, tk, y_, &tret, CV_NORMAL);
      GVINS_ASSERT(flag >= 0, "CVode failed with flag " + std::to_string(flag));
    }
    m_.rhs(tk, yp, dy);
    std::copy(yp, yp + kStates, y);
    if (m_.kind != RouteConfig::Kind::kSegments) {
      const double sigma = m_.path.project(Eigen::Vector2d(yp[kX], yp[kY]), &m_.hint);
      if (end_time_ < 0 && tk > m_.sc.route.static_start + 5.0 && sigma > m_.path_end - 2.0 &&
          std::abs(yp[kV]) < 0.01) {
        end_time_ = tk + m_.sc.route.static_end;
      }
    }
    if (end_time_ >= 0 && tk >= end_time_) done_ = true;
    return true;
  }
  long produced() const { return k_; }
  double endTime() const { return end_time_; }
  long steps() const {
    long n = 0;
    CVodeGetNumSteps(cv_, &n);
    return n;
  }

 private:
  Model& m_;
  double h_;
  long max_samples_;
  double end_time_;
  long k_ = 0;
  bool done_ = false;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, atol_ = nullptr;
  void* cv_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
};

TruthTrajectory::TruthTrajectory(const Scenario& sc, void (*progress)(double, void*), void* progress_user,
                                 TruthStorage storage, double window_s)
    : model_(std::make_unique<Model>()),
      frame_(sc.origin),
      start_time_(sc.start_time),
      storage_(storage),
      window_s_(window_s) {
  Model& m = *model_;
  m.sc = sc;
  m.kind = sc.route.kind;
  m.terrain = detail::Terrain(sc.terrain);
  m.lat0 = sc.origin.lat;
  m.lon0 = sc.origin.lon;
  m.h0 = sc.origin.h;
  m.m0 = meridianRadius(m.lat0) + m.h0;
  m.n0c = (primeVerticalRadius(m.lat0) + m.h0) * std::cos(m.lat0);
  RandomStream route_rng(sc.world_seed, "route");
  for (double& p : m.vib_phase) p = 2.0 * kPi * route_rng.uniform();

  double y0[kStates] = {0, 0, sc.route.initial_heading, 0, 0, 0, 0, 0};
  double max_time = 0.0;
  if (m.kind == RouteConfig::Kind::kSegments) {
    m.plan = detail::planSegments(sc);
    // The start offset is a geodetic offset: X, Y are metre-scaled latitude/longitude differences.
    y0[kX] = sc.route.start_ne.x();
    y0[kY] = sc.route.start_ne.y();
    max_time = m.plan.end_time;
  } else {
    if (m.kind == RouteConfig::Kind::kWaypoints) {
      m.path = detail::Polyline(detail::densify(sc.route.waypoints_ne, 1.0));
      m.path_end = m.path.length();
      max_time = sc.route.static_start + 3.0 * m.path_end / sc.route.cruise_speed + 600.0;
    } else {
      loadReplay(m);
      max_time = m.rec_t.back() + 600.0;
    }
    const auto& pts = m.path.points();
    y0[kX] = pts[0].x();
    y0[kY] = pts[0].y();
    const Eigen::Vector2d d0 = pts[std::min<size_t>(pts.size() - 1, 3)] - pts[0];
    y0[kPsi] = std::atan2(d0.y(), d0.x());
  }

  grid_dt_ = std::min(0.005, 1.0 / sc.imu.rate);
  const long max_samples = static_cast<long>(std::ceil(max_time / grid_dt_)) + 2;
  const double end_time = (m.kind == RouteConfig::Kind::kSegments) ? max_time : -1.0;
  Integrator integrator(m, y0, grid_dt_, max_samples, end_time);
  double y[kStates], dy[kStates];
  // kStreamed keeps the last four samples and finds the profile breaks on the fly, as findProfileBreaks does on the
  // whole grid: the first sample hi with s >= d, then the bisection of at(c).s over [hi - 1, hi]·h, with at()'s
  // sample choice (floor(c/h), which rounding may put one sample either side, clamped to the last interval).
  using Sample = std::array<double, 2 * kStates>;
  std::deque<Sample> last;
  std::vector<double> distances;
  if (storage_ == TruthStorage::kStreamed) distances = profileDistances();
  std::vector<std::pair<double, long>> crossings;  // (distance, hi), not bisected yet
  std::vector<std::pair<double, double>> found;    // (distance, break time)
  auto bisect = [&](long newest, long n, bool all) {
    auto sample = [&](long j) -> const Sample& {
      const long first = newest - static_cast<long>(last.size()) + 1;
      GVINS_ASSERT(j >= first && j <= newest, "truth: profile break outside the kept samples");
      return last[j - first];
    };
    for (auto it = crossings.begin(); it != crossings.end();) {
      const auto [d, hi] = *it;
      if (!all && hi != newest - 1) {
        ++it;
        continue;
      }
      const long lo = hi - 1;
      double a = lo * grid_dt_, b = hi * grid_dt_;
      for (int iter = 0; iter < 60 && b - a > 1e-13; ++iter) {
        const double c = 0.5 * (a + b);
        const long i = std::clamp(static_cast<long>(std::floor(c / grid_dt_)), 0L, n - 2);
        const Sample& s0 = sample(i);
        const Sample& s1 = sample(i + 1);
        double yc[kStates];
        hermite(s0.data(), s1.data(), s0.data() + kStates, s1.data() + kStates, grid_dt_, (c - i * grid_dt_) / grid_dt_,
                yc);
        (yc[kS] < d ? a : b) = c;
      }
      found.push_back({d, b});
      it = crossings.erase(it);
    }
  };
  while (integrator.next(y, dy)) {
    const long k = integrator.produced() - 1;
    if (storage_ == TruthStorage::kWhole) {
      grid_y_.insert(grid_y_.end(), y, y + kStates);
      grid_dy_.insert(grid_dy_.end(), dy, dy + kStates);
    } else {
      Sample both;
      std::copy(y, y + kStates, both.begin());
      std::copy(dy, dy + kStates, both.begin() + kStates);
      if (!last.empty()) {
        for (double d : distances) {
          if (last.back()[kS] < d && d <= y[kS]) crossings.push_back({d, k});
        }
      }
      last.push_back(both);
      if (last.size() > 4) last.pop_front();
      if (k >= 1) bisect(k, k + 1, false);  // the interval (k-2, k-1]: sample k is there for floor(c/h) = k-1
    }
    if (progress && k % 20000 == 0) progress(k * grid_dt_ / max_time, progress_user);
  }
  if (m.kind == RouteConfig::Kind::kSegments) {
    for (const detail::Ramp& r : m.plan.speed.ramps()) {
      profile_breaks_.push_back(r.x0);
      profile_breaks_.push_back(r.x1);
    }
  }
  cvode_steps_ = integrator.steps();
  samples_ = integrator.produced();
  duration_ = (samples_ - 1) * grid_dt_;
  if (m.kind != RouteConfig::Kind::kSegments && integrator.endTime() < 0) {
    throw InputError(sc.file, sc.lineOf("route"), "route", "the driver did not reach the end of the path in time");
  }
  if (storage_ == TruthStorage::kWhole) {
    total_distance_ = grid_y_[grid_y_.size() - kStates + kS];
    findProfileBreaks();
    return;
  }
  total_distance_ = last.back()[kS];
  bisect(samples_ - 1, samples_, true);
  for (const auto& [d, t] : found) {
    if (d < total_distance_) profile_breaks_.push_back(t);  // findProfileBreaks skips d >= the final distance
  }
  std::sort(profile_breaks_.begin(), profile_breaks_.end());
  stream_ = std::make_unique<Integrator>(m, y0, grid_dt_, max_samples, end_time);
}

std::vector<double> TruthTrajectory::profileDistances() const {
  const Model& m = *model_;
  std::vector<double> distances;  // of the vehicle reference point, where an axle meets a profile end
  const double half = m.sc.vehicle.wheelbase / 2.0;
  for (const TerrainFeature& f : m.sc.terrain.features) {
    std::vector<double> ends = {f.at, f.at + f.length};
    if (f.kind == TerrainFeature::Kind::kSlope && f.hold > 0.0) {
      ends.push_back(f.at + f.length + f.hold);
      ends.push_back(f.at + 2.0 * f.length + f.hold);
    }
    for (double e : ends) {
      distances.push_back(e - half);  // front axle
      distances.push_back(e + half);  // rear axle
    }
  }
  if (m.kind == RouteConfig::Kind::kSegments) {
    for (const detail::Ramp& r : m.plan.curvature.ramps()) {
      distances.push_back(r.x0);
      distances.push_back(r.x1);
    }
  }
  return distances;
}

void TruthTrajectory::findProfileBreaks() {
  const std::vector<double> distances = profileDistances();
  // s(t) is non-decreasing: find the grid interval that crosses each distance, then bisect the dense output.
  const long n = static_cast<long>(grid_y_.size() / kStates);
  for (double d : distances) {
    if (d <= grid_y_[kS] || d >= grid_y_[(n - 1) * kStates + kS]) continue;
    long lo = 0, hi = n - 1;  // s(lo) < d <= s(hi)
    while (hi - lo > 1) {
      const long mid = (lo + hi) / 2;
      (grid_y_[mid * kStates + kS] < d ? lo : hi) = mid;
    }
    double a = lo * grid_dt_, b = hi * grid_dt_;
    for (int it = 0; it < 60 && b - a > 1e-13; ++it) {
      const double c = 0.5 * (a + b);
      (at(c).s < d ? a : b) = c;
    }
    profile_breaks_.push_back(b);
  }
  std::sort(profile_breaks_.begin(), profile_breaks_.end());
}

std::vector<double> TruthTrajectory::breakpoints(double t0, double t1) const {
  // Pieces shorter than this are left merged: their quadrature error is far below round-off.
  constexpr double kMinPiece = 1e-10;
  std::vector<double> out;
  const double lo = t0 + kMinPiece, hi = t1 - kMinPiece;
  if (!(hi > lo)) return out;
  for (long k = static_cast<long>(std::ceil(lo / grid_dt_)); k * grid_dt_ < hi; ++k) out.push_back(k * grid_dt_);
  const auto first = std::upper_bound(profile_breaks_.begin(), profile_breaks_.end(), lo);
  for (auto it = first; it != profile_breaks_.end() && *it < hi; ++it) out.push_back(*it);
  std::sort(out.begin(), out.end());
  return out;
}

TruthTrajectory::~TruthTrajectory() = default;

TimeNs TruthTrajectory::endTime() const { return start_time_ + secondsToNs(duration_); }

double TruthTrajectory::totalDistance() const { return total_distance_; }

void TruthTrajectory::advanceTo(long k) const {
  static_assert(sizeof(window_y_.front()) == kStates * sizeof(double), "a window sample holds the kStates values");
  GVINS_ASSERT(k >= window_first_,
               "truth: time " + std::to_string(k * grid_dt_) + " s is older than the streamed window (" +
                   std::to_string(window_s_) + " s behind the latest time asked)");
  while (window_first_ + static_cast<long>(window_y_.size()) <= k) {
    std::array<double, kStates> y, dy;
    GVINS_ASSERT(stream_->next(y.data(), dy.data()), "truth: the streamed integration ended early");
    window_y_.push_back(y);
    window_dy_.push_back(dy);
  }
  // Forget what lies more than the window behind k (references to the samples kept stay valid: deque).
  const long keep_from = k - static_cast<long>(std::ceil(window_s_ / grid_dt_));
  while (window_first_ < keep_from) {
    window_y_.pop_front();
    window_dy_.pop_front();
    ++window_first_;
  }
}

const double* TruthTrajectory::gridY(long k) const {
  if (storage_ == TruthStorage::kWhole) return &grid_y_[k * kStates];
  return window_y_[k - window_first_].data();
}

const double* TruthTrajectory::gridDy(long k) const {
  if (storage_ == TruthStorage::kWhole) return &grid_dy_[k * kStates];
  return window_dy_[k - window_first_].data();
}

TruthState TruthTrajectory::atTime(TimeNs t, bool derivatives) const {
  return at(nsToSeconds(t - start_time_), derivatives);
}

TruthState TruthTrajectory::at(double time, bool derivatives) const {
  time = std::clamp(time, 0.0, duration_);
  const long n = samples_;
  long i = static_cast<long>(std::floor(time / grid_dt_));
  i = std::clamp(i, 0L, n - 2);
  const double h = grid_dt_;
  const double u = (time - i * h) / h;
  if (storage_ == TruthStorage::kStreamed) advanceTo(i + 1);
  // Cubic Hermite with the exact derivatives at both grid samples.
  double y[kStates];
  hermite(gridY(i), gridY(i + 1), gridDy(i), gridDy(i + 1), h, u, y);
  TruthState st = evaluate(time, y);
  if (derivatives) {
    const double dt = 5e-6;
    const TruthState a = at(time - dt), b = at(time + dt);
    const double span = b.time - a.time;
    if (span > 0) {
      st.a_w = (b.v_w - a.v_w) / span;
      st.alpha_b = (b.omega_eb_b - a.omega_eb_b) / span;
      st.f_b = (b.v_b - a.v_b) / span + st.dvel_integrand;
    }
  }
  return st;
}

TruthState TruthTrajectory::evaluate(double time, const double* y) const {
  const Model& m = *model_;
  const Basics b = m.basics(time, y);
  TruthState st;
  st.time = time;
  st.t = start_time_ + secondsToNs(time);
  st.geo = Geodetic{b.lat, b.lon, b.h};
  st.s = b.s;
  st.speed = b.v;
  st.rpy = Eigen::Vector3d(b.roll, b.pitch, b.psi);
  st.R_n_b = rotationFromEuler(st.rpy);
  st.rpy = eulerFromRotation(st.R_n_b);
  st.v_n = Eigen::Vector3d(b.v * std::cos(b.psi), b.v * std::sin(b.psi), -b.h_dot);
  st.r_e = geodeticToEcef(st.geo);
  st.p_w = frame_.ecefToLocal(st.r_e);
  const Eigen::Matrix3d R_w_n = frame_.rotationWFromEcef() * rotationEcefFromNed(b.lat, b.lon);
  st.v_w = R_w_n * st.v_n;
  st.R_w_b = R_w_n * st.R_n_b;
  const Eigen::Matrix3d R_b_n = st.R_n_b.transpose();
  st.v_b = R_b_n * st.v_n;
  const Eigen::Vector3d omega_en_n(b.lon_dot * std::cos(b.lat), -b.lat_dot, -b.lon_dot * std::sin(b.lat));
  const Eigen::Vector3d omega_ie_n = m.sc.imu.earth_rotation ? earthRateNed(b.lat) : Eigen::Vector3d::Zero();
  const double sr = std::sin(b.roll), cr = std::cos(b.roll), sp = std::sin(b.pitch), cp = std::cos(b.pitch);
  // ZYX Euler rates to body rates of b relative to n.
  const Eigen::Vector3d omega_nb_b(b.roll_dot - b.psi_dot * sp, b.pitch_dot * cr + b.psi_dot * sr * cp,
                                   -b.pitch_dot * sr + b.psi_dot * cr * cp);
  st.omega_eb_b = omega_nb_b + R_b_n * omega_en_n;
  st.omega_ib_b = st.omega_eb_b + R_b_n * omega_ie_n;
  const Eigen::Vector3d g_n(0.0, 0.0, normalGravity(b.lat, b.h));
  st.dvel_integrand = st.omega_eb_b.cross(st.v_b) + R_b_n * (2.0 * omega_ie_n.cross(st.v_n) - g_n);
  return st;
}

}  // namespace gvins::sim
