#include "gvins/estimator/frontend/image_noise.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "gvins/common/error.h"

namespace gvins {

double estimateImageNoiseSigma(const cv::Mat& gray, int row_step) {
  GVINS_ASSERT(gray.type() == CV_8UC1, "noise estimation needs an 8-bit gray image");
  GVINS_ASSERT(row_step >= 1, "row step must be positive");
  if (gray.rows < 3 || gray.cols < 3) return 0.0;
  // |response| <= 16 * 255 = 4080: an integer histogram holds it exactly.
  std::vector<uint32_t> histogram(4081, 0);
  uint64_t count = 0;
  for (int v = 1; v + 1 < gray.rows; v += row_step) {
    const uint8_t* up = gray.ptr<uint8_t>(v - 1);
    const uint8_t* row = gray.ptr<uint8_t>(v);
    const uint8_t* down = gray.ptr<uint8_t>(v + 1);
    for (int u = 1; u + 1 < gray.cols; ++u) {
      const int corners = up[u - 1] + up[u + 1] + down[u - 1] + down[u + 1];
      const int edges = up[u] + down[u] + row[u - 1] + row[u + 1];
      const int response = corners - 2 * edges + 4 * row[u];
      ++histogram[static_cast<size_t>(std::abs(response))];
      ++count;
    }
  }
  // Median of |response|: the values of bin k are taken as spread uniformly over [k - 0.5, k + 0.5) (bin 0 over
  // [0, 0.5), the half of the symmetric bin that is non-negative).
  const double half = 0.5 * static_cast<double>(count);
  double below = 0.0;
  for (size_t k = 0; k < histogram.size(); ++k) {
    const double in_bin = histogram[k];
    if (below + in_bin >= half && in_bin > 0.0) {
      const double lo = k == 0 ? 0.0 : static_cast<double>(k) - 0.5;
      const double width = k == 0 ? 0.5 : 1.0;
      const double median = lo + width * (half - below) / in_bin;
      return 1.4826 * median / 6.0;
    }
    below += in_bin;
  }
  return 0.0;
}

}  // namespace gvins
