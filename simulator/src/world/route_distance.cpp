#include "gvins/simulator/world/route_distance.h"

#include <algorithm>
#include <numeric>

#include "gvins/common/error.h"

namespace gvins::sim::world {

namespace {

constexpr double kBisectionToleranceS = 1e-6;  // s, where the search over [0, duration] stops
// m: s(t) is non-decreasing but for rounding (a stop's plateau wobbles by a few ulps, and so does the static end):
// the bisection's answers are inferred only where s(t) is this far from the distance sought, and asked of the truth
// wherever it is closer (all through a stop at that very distance, as the random-access bisection did).
constexpr double kDistanceNoiseM = 1e-9;
constexpr double kWindowMarginS = 0.1;  // s, beyond a bracket's span (the Hermite's grid samples)

// Calls visit(t, s(t)) at t = 0, step, 2 step, ... (accumulated, as the table always was) and at the duration.
template <class Visit>
void walkRoute(const TruthTrajectory& truth, Visit&& visit) {
  for (double t = 0.0;; t += kRouteTableStepS) {
    const double tc = std::min(t, truth.duration());
    visit(tc, truth.at(tc).s);
    if (tc >= truth.duration()) break;
  }
}

// Over a forward sequence of (t, s(t)) ending at the duration, each distance's bracket: t_below, the last t with
// s(t) < distance - noise (-1 if none), and t_at, the first t with s(t) >= distance + noise (the duration if none).
// Outside (t_below, t_at) the bisection's answers are known; resolved(i, t_below, t_at, reached) is called at t_at,
// with reached = false when the route ends below the distance (s(duration) < distance).
class BracketFinder {
 public:
  explicit BracketFinder(const std::vector<double>& distances)
      : d_(distances), order_(distances.size()), below_(distances.size(), -1.0) {
    std::iota(order_.begin(), order_.end(), size_t{0});
    std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return d_[a] < d_[b]; });
  }
  template <class Resolved>
  void add(double t, double s, Resolved&& resolved) {
    for (; next_ < order_.size() && d_[order_[next_]] + kDistanceNoiseM <= s; ++next_) {
      resolved(order_[next_], below_[order_[next_]], t, true);
    }
    for (size_t k = order_.size(); k-- > next_ && d_[order_[k]] - kDistanceNoiseM > s;) below_[order_[k]] = t;
    last_t_ = t;
    last_s_ = s;
  }
  // The end of the route: the distances within the noise of its end are bracketed up to it.
  template <class Resolved>
  void finish(Resolved&& resolved) {
    for (; next_ < order_.size(); ++next_) {
      const size_t i = order_[next_];
      resolved(i, below_[i], last_t_, last_s_ >= d_[i]);
    }
  }

 private:
  const std::vector<double>& d_;
  std::vector<size_t> order_;  // ascending distance
  std::vector<double> below_;
  size_t next_ = 0;  // order_[next_...] not resolved yet
  double last_t_ = 0.0, last_s_ = 0.0;
};

// The first instant with s(t) >= s by bisection over [0, duration], knowing the answers at or before t_below (below)
// and at or after t_at (not below): only the midpoints between ask the truth.
double bisectFirstInstant(const TruthTrajectory& truth, double s, double t_below, double t_at) {
  double lo = 0.0, hi = truth.duration();
  while (hi - lo > kBisectionToleranceS) {
    const double t = 0.5 * (lo + hi);
    const bool below = t <= t_below ? true : t >= t_at ? false : truth.at(t).s < s;
    (below ? lo : hi) = t;
  }
  return hi;
}

}  // namespace

RouteDistanceTable::RouteDistanceTable(const TruthTrajectory& truth) {
  walkRoute(truth, [this](double t, double s) {
    t_.push_back(t);
    s_.push_back(s);
  });
}

size_t RouteDistanceTable::firstAtOrBeyond(double s) const {
  return static_cast<size_t>(std::lower_bound(s_.begin(), s_.end(), s) - s_.begin());
}

size_t RouteDistanceTable::firstBeyond(double s) const {
  return static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
}

double timesAtDistancesWindow(const RouteDistanceTable& table, const std::vector<double>& distances) {
  BracketFinder finder(distances);
  double span = 0.0;
  auto resolved = [&](size_t, double t_below, double t_at, bool reached) {
    if (reached) span = std::max(span, t_at - std::max(t_below, 0.0));
  };
  for (size_t k = 0; k < table.size(); ++k) finder.add(table.times()[k], table.distances()[k], resolved);
  finder.finish(resolved);
  return span + kWindowMarginS;
}

bool tryTimesAtDistances(const TruthTrajectory& truth, const std::vector<double>& distances,
                         std::vector<double>* times) {
  std::vector<double> out(distances.size(), truth.duration());  // never reached: the duration
  BracketFinder finder(distances);
  bool fits = true;
  // Each distance is bisected when the walk reaches the end of its bracket: the truth is asked inside the bracket,
  // behind the newest time asked by the bracket's span, which a streamed truth's window must hold.
  auto resolved = [&](size_t i, double t_below, double t_at, bool reached) {
    if (!reached || !fits) return;
    if (truth.storage() == TruthStorage::kStreamed &&
        t_at - std::max(t_below, 0.0) + kWindowMarginS > truth.windowS()) {
      fits = false;
      return;
    }
    out[i] = bisectFirstInstant(truth, distances[i], t_below, t_at);
  };
  walkRoute(truth, [&](double t, double s) { finder.add(t, s, resolved); });
  finder.finish(resolved);
  if (fits) *times = std::move(out);
  return fits;
}

std::vector<double> timesAtDistances(const TruthTrajectory& truth, const std::vector<double>& distances) {
  std::vector<double> out;
  GVINS_ASSERT(tryTimesAtDistances(truth, distances, &out),
               "timesAtDistances: the streamed truth's window is shorter than a bracket (timesAtDistancesWindow)");
  return out;
}

}  // namespace gvins::sim::world
