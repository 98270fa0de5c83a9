#pragma once
/// The standard deviation of an image's pixel noise, estimated from the image alone, so that the reference-patch
/// alignment can tell a noisy match from a wrong one (affine_refiner.h): in a dark tunnel at full gain the noise
/// alone lowers the correlation of a perfectly aligned 15x15 patch below what the appearance test accepts.
///
/// Immerkær, "Fast Noise Variance Estimation", Computer Vision and Image Understanding 64(2), 1996: the mask
///   [ 1 -2  1 ]
///   [-2  4 -2 ]
///   [ 1 -2  1 ]
/// (the difference of two Laplacians) cancels image structure up to second order, and on white noise of standard
/// deviation sigma its response has standard deviation 6 sigma (the root of the sum of its squared weights, 36).
/// Where the paper averages |response| over the image, the median is taken here (sigma = 1.4826 median / 6), so
/// that edges and corners, whose response is not small, do not bias it up.

#include <opencv2/core.hpp>

namespace gvins {

/// The noise standard deviation (gray levels) of an 8-bit gray image, from the mask response on every
/// `row_step`-th interior row (all interior columns). 0 for an image under 3x3 pixels. The median is read from an
/// integer histogram with linear interpolation inside its bin, so that noise below one gray level (bright frames)
/// does not collapse to 0 by quantization.
double estimateImageNoiseSigma(const cv::Mat& gray, int row_step = 4);

}  // namespace gvins
