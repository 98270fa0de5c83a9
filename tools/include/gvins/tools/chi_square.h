#pragma once
/// The chi-square distribution, for the consistency bounds of NEES averaged over Monte Carlo runs.

namespace gvins::tools {

/// Regularized lower incomplete gamma function P(a, x) = γ(a, x) / Γ(a), a > 0, x >= 0: the series for
/// x < a + 1 and the continued fraction (modified Lentz) otherwise, as in Press et al., Numerical Recipes,
/// 3rd ed., §6.2. Relative accuracy about 1e-15.
double regularizedGammaP(double a, double x);

/// CDF of the chi-square distribution with `dof` degrees of freedom: P(dof / 2, x / 2).
double chiSquareCdf(double x, double dof);

/// The `probability` quantile (0 < probability < 1) of the chi-square distribution with `dof` > 0 degrees of
/// freedom: the x with chiSquareCdf(x, dof) = probability, by bisection to full double precision.
double chiSquareQuantile(double probability, double dof);

/// Two-sided acceptance interval of the average NEES over `runs` independent runs of a `dof`-dimensional error
/// (Bar-Shalom, Li, Kirubarajan, Estimation with Applications to Tracking and Navigation, 2001, §5.4.2):
/// runs · ANEES ~ χ²(runs · dof), so ANEES lies in [χ²_{(1-c)/2}(runs·dof), χ²_{(1+c)/2}(runs·dof)] / runs with
/// probability `confidence` c when the estimator is consistent.
struct AneesBounds {
  double lower = 0.0;
  double upper = 0.0;
};
AneesBounds aneesBounds(int dof, int runs, double confidence = 0.95);

}  // namespace gvins::tools
