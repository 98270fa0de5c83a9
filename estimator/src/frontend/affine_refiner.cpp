#include "gvins/estimator/frontend/affine_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "gvins/common/error.h"

namespace gvins {

namespace {

/// Bilinear sample of an 8-bit image at (x, y); the caller guarantees 0 <= x < cols - 1, 0 <= y < rows - 1.
inline float bilinear(const cv::Mat& image, float x, float y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  const uint8_t* r0 = image.ptr<uint8_t>(y0) + x0;
  const uint8_t* r1 = r0 + image.step[0];
  const float top = static_cast<float>(r0[0]) + fx * (static_cast<float>(r0[1]) - static_cast<float>(r0[0]));
  const float bottom = static_cast<float>(r1[0]) + fx * (static_cast<float>(r1[1]) - static_cast<float>(r1[0]));
  return top + fy * (bottom - top);
}

/// True when the whole warped window (its four corners: an affine map keeps it convex) lies where bilinear
/// sampling is defined.
bool windowInside(const AffineWarp& w, const AffineTemplate& tmpl, int cols, int rows) {
  const double side = 2.0 * tmpl.half;
  const Eigen::Vector2d o = tmpl.origin.cast<double>();
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d x = o + Eigen::Vector2d((c & 1) ? side : 0.0, (c & 2) ? side : 0.0);
    const Eigen::Vector2d y = w.A * x + w.t;
    if (!(y.x() >= 0.0 && y.y() >= 0.0 && y.x() < cols - 1.001 && y.y() < rows - 1.001)) return false;
  }
  return true;
}

}  // namespace

AffineRefiner::AffineRefiner(const RefineConfig& config) : config_(config) { config_.validate(); }

std::shared_ptr<const AffineTemplate> AffineRefiner::makeTemplate(const cv::Mat& image, const Eigen::Vector2d& x0,
                                                                  double noise_sigma) const {
  GVINS_ASSERT(image.type() == CV_8UC1, "refiner needs an 8-bit gray image");
  const int half = config_.window_px / 2;
  // The template lies on the integer pixel grid around x0 (exact values and central-difference gradients, no
  // interpolation blur); its offsets relative to x0 are fractional.
  const int cu = static_cast<int>(std::lround(x0.x())), cv_ = static_cast<int>(std::lround(x0.y()));
  if (!x0.allFinite() || cu - half - 1 < 0 || cv_ - half - 1 < 0 || cu + half + 1 >= image.cols ||
      cv_ + half + 1 >= image.rows)
    return nullptr;
  auto tmpl = std::make_shared<AffineTemplate>();
  tmpl->half = half;
  tmpl->origin = Eigen::Vector2f(static_cast<float>(cu - half - x0.x()), static_cast<float>(cv_ - half - x0.y()));
  const int side = 2 * half + 1, n = side * side;
  std::vector<double> value(static_cast<size_t>(n));
  Eigen::Matrix<double, Eigen::Dynamic, 6> sd(n, 6);
  double mean = 0.0;
  for (int j = 0; j < side; ++j) {
    const uint8_t* row = image.ptr<uint8_t>(cv_ - half + j);
    const uint8_t* up = image.ptr<uint8_t>(cv_ - half + j - 1);
    const uint8_t* down = image.ptr<uint8_t>(cv_ - half + j + 1);
    for (int i = 0; i < side; ++i) {
      const int u = cu - half + i, k = j * side + i;
      value[static_cast<size_t>(k)] = row[u];
      mean += row[u];
      const double gx = 0.5 * (static_cast<double>(row[u + 1]) - row[u - 1]);
      const double gy = 0.5 * (static_cast<double>(down[u]) - up[u]);
      const double x = tmpl->origin.x() + i, y = tmpl->origin.y() + j;
      // Steepest descent of the affine warp at the identity (Baker & Matthews 2004, §4.2): grad T . dW/dp.
      sd.row(k) << gx * x, gx * y, gy * x, gy * y, gx, gy;
    }
  }
  mean /= n;
  // Project the appearance subspace span{1, T - mean} out of the steepest-descent images: the geometric update
  // then ignores gain and bias (Baker & Matthews' "project out" algorithm for linear appearance variation).
  Eigen::VectorXd centred(n);
  for (int k = 0; k < n; ++k) centred(k) = value[static_cast<size_t>(k)] - mean;
  const double norm2 = centred.squaredNorm();
  if (norm2 <= 0.0) return nullptr;
  const double noise_var = config_.account_for_noise ? noise_sigma * noise_sigma : 0.0;
  const double signal_var = norm2 / n - noise_var;
  if (!(signal_var > config_.min_snr * noise_var)) return nullptr;  // texture drowned in noise: LK alone
  for (int c = 0; c < 6; ++c) {
    sd.col(c).array() -= sd.col(c).mean();
    sd.col(c) -= (centred.dot(sd.col(c)) / norm2) * centred;
  }
  const Eigen::Matrix<double, 6, 6> H = sd.transpose() * sd;
  // Texture check on the translation block: the weakest direction's RMS gradient (gray levels / px), less what
  // the noise contributes (a central difference of white noise has variance sigma^2 / 2).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> translation(H.block<2, 2>(4, 4));
  if (translation.eigenvalues()(0) / n - 0.5 * noise_var < config_.min_gradient * config_.min_gradient)
    return nullptr;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(H);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return nullptr;
  const Eigen::Matrix<double, 6, Eigen::Dynamic> G = ldlt.solve(sd.transpose());
  if (!G.allFinite()) return nullptr;
  tmpl->centred.resize(static_cast<size_t>(n));
  tmpl->update.resize(static_cast<size_t>(6 * n));
  for (int k = 0; k < n; ++k) {
    tmpl->centred[static_cast<size_t>(k)] = static_cast<float>(centred(k));
    for (int c = 0; c < 6; ++c) tmpl->update[static_cast<size_t>(6 * k + c)] = static_cast<float>(G(c, k));
  }
  tmpl->centred_norm2 = norm2;
  tmpl->mean = mean;
  tmpl->noise_var = noise_var;
  tmpl->signal_var = signal_var;
  return tmpl;
}

RefineResult AffineRefiner::refine(const AffineTemplate& tmpl, const cv::Mat& image, const AffineWarp& initial,
                                   double noise_sigma) const {
  GVINS_ASSERT(image.type() == CV_8UC1, "refiner needs an 8-bit gray image");
  RefineResult res;
  res.warp = initial;
  if (!initial.A.allFinite() || !initial.t.allFinite() ||
      !windowInside(initial, tmpl, image.cols, image.rows)) {
    res.status = RefineStatus::kOutside;
    return res;
  }
  const int side = 2 * tmpl.half + 1;
  const float n = static_cast<float>(side * side);
  AffineWarp w = initial;
  double rho = 0.0;
  double last_motion = std::numeric_limits<double>::infinity();
  for (int it = 0; it < config_.max_iterations; ++it) {
    if (!windowInside(w, tmpl, image.cols, image.rows)) {
      res.status = RefineStatus::kDiverged;
      res.warp = w;
      return res;
    }
    // Sample the current image on the warped grid: y(i, j) = A (origin + (i, j)) + t, stepped along A's columns.
    const Eigen::Vector2f col0 = w.A.col(0).cast<float>(), col1 = w.A.col(1).cast<float>();
    const Eigen::Vector2f start = (w.A * tmpl.origin.cast<double>() + w.t).cast<float>();
    float sum = 0.0f, sum2 = 0.0f, cross = 0.0f;
    float g[6] = {0, 0, 0, 0, 0, 0};
    const float* upd = tmpl.update.data();
    const float* cen = tmpl.centred.data();
    for (int j = 0; j < side; ++j) {
      Eigen::Vector2f y = start + static_cast<float>(j) * col1;
      for (int i = 0; i < side; ++i, y += col0, upd += 6, ++cen) {
        const float v = bilinear(image, y.x(), y.y());
        sum += v;
        sum2 += v * v;
        cross += v * *cen;
        // The steepest-descent rows are orthogonal to 1 and to T - mean, so sum G r = sum G I / gain.
        for (int c = 0; c < 6; ++c) g[c] += upd[c] * v;
      }
    }
    // Gain/bias in closed form: regression of the warped patch on the template.
    const double gain = cross / tmpl.centred_norm2;
    const double mean_i = sum / n;
    const double var_i = std::max(0.0, static_cast<double>(sum2) - n * mean_i * mean_i);
    res.gain = gain;
    res.iterations = it + 1;
    rho = var_i > 0.0 ? cross / std::sqrt(var_i * tmpl.centred_norm2) : 0.0;
    if (!(gain > 0.0)) break;  // anti-correlated or flat: no meaningful update
    res.bias = mean_i - gain * tmpl.mean;
    Eigen::Matrix<double, 6, 1> dp;
    for (int c = 0; c < 6; ++c) dp(c) = g[c] / gain;
    // Inverse composition (Baker & Matthews 2004, §3.2): W <- W o W(dp)^-1, with W(dp): x -> dA x + dt.
    Eigen::Matrix2d dA;
    dA << 1.0 + dp(0), dp(1), dp(2), 1.0 + dp(3);
    const double det = dA.determinant();
    if (!(std::abs(det) > 1e-6)) break;
    const Eigen::Matrix2d dA_inv = dA.inverse();
    const Eigen::Vector2d dt(dp(4), dp(5));
    const AffineWarp previous = w;
    w.A = previous.A * dA_inv;
    w.t = previous.t - w.A * dt;
    // Convergence of the track position (the image of the detection point). The linear part is only a means to
    // that end: on edge-like patches it is weakly determined and may still creep when the position has settled.
    const double motion = (w.t - previous.t).norm();
    if (!w.A.allFinite() || !w.t.allFinite()) break;
    last_motion = motion;
    if (motion < config_.epsilon_px) break;
  }
  res.warp = w;
  if (config_.account_for_noise && rho > 0.0 && res.gain > 0.0 && tmpl.signal_var > 0.0) {
    // T = S + N_T and I = g S + b + N_I with independent noise: a perfect match correlates at most
    // rho_max = 1 / sqrt((1 + var N_T / var S) (1 + var N_I / (g^2 var S))); judge rho against that.
    const double current_noise_var = noise_sigma * noise_sigma;
    const double rho_max = 1.0 / std::sqrt((1.0 + tmpl.noise_var / tmpl.signal_var) *
                                           (1.0 + current_noise_var / (res.gain * res.gain * tmpl.signal_var)));
    rho = std::min(1.0, rho / rho_max);
  }
  res.dissimilarity = rho > 0.0 ? std::sqrt(std::max(0.0, 1.0 - rho * rho)) : 1.0;
  // Where the translation is coupled to a weakly determined linear part (edge-like patches, strong perspective)
  // Gauss-Newton converges only linearly: a last step within 5 epsilon still leaves the position within a few
  // hundredths of a pixel; anything slower is not a match.
  const bool converged = last_motion < 5.0 * config_.epsilon_px;
  if (!converged || !w.A.allFinite() || !w.t.allFinite()) {
    res.status = RefineStatus::kDiverged;
    return res;
  }
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(w.A);
  const double s1 = svd.singularValues()(0), s2 = svd.singularValues()(1);
  const double scale = std::sqrt(std::abs(w.A.determinant()));
  if (w.A.determinant() <= 0.0 || scale < config_.min_scale || scale > config_.max_scale ||
      s1 > config_.max_anisotropy * s2) {
    res.status = RefineStatus::kDegenerate;
    return res;
  }
  if ((w.t - initial.t).norm() > config_.max_shift_px) {
    res.status = RefineStatus::kShifted;
    return res;
  }
  if (res.gain < config_.min_gain || res.gain > config_.max_gain ||
      res.dissimilarity > config_.max_dissimilarity) {
    res.status = RefineStatus::kDissimilar;
    return res;
  }
  res.status = RefineStatus::kOk;
  return res;
}

}  // namespace gvins
