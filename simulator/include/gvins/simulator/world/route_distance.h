#pragma once
/// What the world generator needs of the whole route, made from a truth walked forward once: the travelled distance
/// s(t) tabulated every kRouteTableStepS, and the instants the route reaches given distances. A streamed truth
/// (TruthStorage::kStreamed) answers only within its window behind the newest time asked: the searches go back by a
/// bracket (timesAtDistancesWindow; RouteGround's refinement by a coarse interval, RouteGround::windowNeeded), which
/// the route's table tells before the walk. A whole truth gives the same numbers through the same walk (one way
/// through, so a streamed and a whole simulation make the same world). doc/world_generator.md, "The route from a
/// streamed truth".

#include <cstddef>
#include <vector>

#include "gvins/simulator/truth_trajectory.h"

namespace gvins::sim::world {

/// s, the table's step (s of time); 16 bytes of table per step (320 B per second of route).
inline constexpr double kRouteTableStepS = 0.05;

/// s(t) at t = 0, kRouteTableStepS, 2 kRouteTableStepS, ... (accumulated), and at the duration.
class RouteDistanceTable {
 public:
  /// Walks `truth` forward from its start to its end once.
  explicit RouteDistanceTable(const TruthTrajectory& truth);

  const std::vector<double>& times() const { return t_; }      ///< s since the start, ascending
  const std::vector<double>& distances() const { return s_; }  ///< m travelled at times(), non-decreasing
  double total() const { return s_.back(); }                   ///< m travelled at the end
  /// The first index with distances()[i] >= s (size() when the route never gets there).
  size_t firstAtOrBeyond(double s) const;
  /// The first index with distances()[i] > s (size() when none).
  size_t firstBeyond(double s) const;
  size_t size() const { return t_.size(); }

 private:
  std::vector<double> t_, s_;
};

/// The instant (s since the start) the truth has travelled each of `distances` (m; any order; the duration where
/// the route never gets there): the bisection of s(t) over [0, duration] to 1 µs, bit for bit, from one forward
/// walk of `truth`. s(t) is non-decreasing (the vehicle never reverses) but for rounding: the bisection's answers
/// are known without asking the truth where s(t) is more than 1e-9 m below the distance (before the bracket) or
/// above it (after), and the truth is asked in between, the bracket, behind the newest time asked. The bracket is
/// a table step, except where the route stops at that very distance (or starts or ends there): then the stop is
/// inside, and the bisection lands where the rounding of s(t) along the stop takes it, as the random-access one did.
/// A streamed `truth` must be at its start with a window of at least timesAtDistancesWindow.
std::vector<double> timesAtDistances(const TruthTrajectory& truth, const std::vector<double>& distances);

/// timesAtDistances, or false (and `times` untouched) when a bracket is longer than the window of a streamed `truth`
/// (which has then been walked to its end).
bool tryTimesAtDistances(const TruthTrajectory& truth, const std::vector<double>& distances,
                         std::vector<double>* times);

/// The window (s) a streamed truth needs for timesAtDistances(truth, distances): the longest bracket plus a margin,
/// from the route's table.
double timesAtDistancesWindow(const RouteDistanceTable& table, const std::vector<double>& distances);

}  // namespace gvins::sim::world
