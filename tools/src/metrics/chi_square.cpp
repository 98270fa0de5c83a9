#include "gvins/tools/chi_square.h"

#include <cmath>
#include <limits>

#include "gvins/common/error.h"

namespace gvins::tools {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTiny = 1e-300;  // keeps the Lentz recursion away from division by zero

/// Σ x^n / (a (a+1) ... (a+n)), the series of γ(a, x) e^x x^-a (converges fast for x < a + 1).
double gammaSeries(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * kEps) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

/// Q(a, x) = 1 - P(a, x) by its continued fraction (converges fast for x >= a + 1).
double gammaContinuedFraction(double a, double x) {
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEps) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double regularizedGammaP(double a, double x) {
  GVINS_ASSERT(a > 0.0 && x >= 0.0, "regularizedGammaP needs a > 0 and x >= 0");
  if (x == 0.0) return 0.0;
  return x < a + 1.0 ? gammaSeries(a, x) : 1.0 - gammaContinuedFraction(a, x);
}

double chiSquareCdf(double x, double dof) { return x <= 0.0 ? 0.0 : regularizedGammaP(0.5 * dof, 0.5 * x); }

double chiSquareQuantile(double probability, double dof) {
  GVINS_ASSERT(probability > 0.0 && probability < 1.0 && dof > 0.0, "chiSquareQuantile needs 0 < p < 1, dof > 0");
  // The CDF is monotonic: bracket the quantile, then halve the bracket until it no longer shrinks.
  double lo = 0.0;
  double hi = dof + 10.0 * std::sqrt(2.0 * dof) + 10.0;
  while (chiSquareCdf(hi, dof) < probability) hi *= 2.0;
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (chiSquareCdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

AneesBounds aneesBounds(int dof, int runs, double confidence) {
  GVINS_ASSERT(dof > 0 && runs > 0 && confidence > 0.0 && confidence < 1.0, "aneesBounds: bad arguments");
  const double k = static_cast<double>(dof) * runs;
  return {chiSquareQuantile(0.5 * (1.0 - confidence), k) / runs, chiSquareQuantile(0.5 * (1.0 + confidence), k) / runs};
}

}  // namespace gvins::tools
