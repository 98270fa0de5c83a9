#pragma once
// The smooth inputs of the vehicle model: speed in time and curvature along the path (segments routes),
// the terrain under the wheels, and the polyline a driver follows (waypoints, replay). Every profile is built
// from the C³ septic smoothstep, so specific force and angular rate are continuous with continuous derivatives
// (no impulses in the IMU).

#include <vector>

#include <Eigen/Core>

#include "gvins/simulator/scenario.h"

namespace gvins::sim::detail {

/// S(u) = 35u⁴ − 84u⁵ + 70u⁶ − 20u⁷ on [0, 1] (0 outside below, 1 above); S', S'', S''' vanish at both ends.
double smoothStep(double u);
double smoothStepD1(double u);  ///< dS/du
double smoothStepD2(double u);  ///< d²S/du²
/// ∫_0^u S(x) dx (u clamped to [0, 1]; ∫_0^1 S = 1/2).
double smoothStepIntegral(double u);

/// A piecewise value that eases from `from` to `to` over [x0, x1] and is constant elsewhere.
struct Ramp {
  double x0 = 0.0, x1 = 0.0, from = 0.0, to = 0.0;
};

/// A value as a sum of ramps (a piecewise smooth function of one variable). value(x) = v0 + Σ ramp deltas.
///
/// A day-long route has thousands of ramps, and summing all of them at every evaluation made simulating quadratic
/// in the route's length (67 % of a 24 h study's worker time; doc/memory.md). When the ramps come in order (x0 and
/// x1 non-decreasing, positive widths: every route the planner makes), only those around x are evaluated: the
/// finished ones before them contribute exactly their deltas, added up once in the same order, and the future ones
/// exactly zero. The sums are then the same bits as the plain loop over every ramp (ramp_sum_test.cpp).
class RampSum {
 public:
  void setInitial(double v0);
  void add(const Ramp& r);
  double value(double x) const;
  double derivative(double x) const;
  double secondDerivative(double x) const;
  /// ∫_{x_start}^{x} value (x_start = where integration starts, x >= x_start).
  const std::vector<Ramp>& ramps() const { return ramps_; }

  /// The plain sums over every ramp (the definition; for the tests).
  double valueAllRamps(double x) const;
  double derivativeAllRamps(double x) const;
  double secondDerivativeAllRamps(double x) const;

 private:
  /// The ramps that are neither finished nor still to come at x: [first, last). The whole range when the ramps
  /// are not in order.
  void activeRange(double x, size_t* first, size_t* last) const;
  /// start + the terms of ramps [first, last) in order: the value's (order 0) or a derivative's (1, 2).
  double sum(double x, int order, size_t first, size_t last, double start) const;

  double v0_ = 0.0;
  std::vector<Ramp> ramps_;
  bool ordered_ = true;                ///< x0 and x1 non-decreasing and x1 > x0 for every ramp
  std::vector<double> finished_{0.0};  ///< finished_[k] = v0 + delta_0 + ... + delta_{k-1}, added in this order
};

/// The planned speed (in time) and curvature (along the path) of a segments route.
struct SegmentPlan {
  RampSum speed;          ///< horizontal speed (m/s) as a function of time since start (s)
  RampSum curvature;      ///< geodesic curvature (1/m, positive = right turn) as a function of distance s (m)
  double end_time = 0.0;  ///< s, end of the route including the final static period
};

/// Plans the segments route of `sc`. Throws InputError (naming the file, the segment and its line) if a segment
/// cannot be driven.
SegmentPlan planSegments(const Scenario& sc);

/// Terrain heights under the wheels as functions of the travelled distance s.
class Terrain {
 public:
  explicit Terrain(const TerrainConfig& config) : config_(config) {}
  /// Height (m, up) of the left and right wheel tracks at distance s, with d/ds and d²/ds².
  void heights(double s, double* z_left, double* z_right, double* dz_left = nullptr, double* dz_right = nullptr) const;

 private:
  TerrainConfig config_;
};

/// A polyline in the north/east map plane with arc-length parameter.
class Polyline {
 public:
  Polyline() = default;
  explicit Polyline(std::vector<Eigen::Vector2d> points);
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  Eigen::Vector2d pointAt(double sigma) const;
  /// Arc parameter of the point nearest to p, searched in the segments around `hint` (updated).
  double project(const Eigen::Vector2d& p, size_t* hint) const;
  const std::vector<Eigen::Vector2d>& points() const { return pts_; }
  const std::vector<double>& arc() const { return arc_; }

 private:
  std::vector<Eigen::Vector2d> pts_;
  std::vector<double> arc_;
};

/// Densifies a corner polyline to points every `step` m.
std::vector<Eigen::Vector2d> densify(const std::vector<Eigen::Vector2d>& pts, double step);

}  // namespace gvins::sim::detail
