#include "gvins/simulator/render/image_io.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "gvins/common/error.h"

namespace gvins::sim::render {

void writeGrayPng(const std::string& path, const GrayImage& image) {
  GVINS_ASSERT(image.pixels.size() == static_cast<size_t>(image.width) * image.height, "image size mismatch");
  const cv::Mat mat(image.height, image.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
  bool ok = false;
  try {
    ok = cv::imwrite(path, mat, {cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw InputError(path, 0, "", std::string("cannot write PNG: ") + e.what());
  }
  if (!ok) throw InputError(path, 0, "", "cannot write PNG");
}

GrayImage readGrayImage(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, "", "image file not found");
  const cv::Mat mat = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (mat.empty()) throw InputError(path, 0, "", "cannot decode image");
  GrayImage image;
  image.width = mat.cols;
  image.height = mat.rows;
  image.pixels.resize(static_cast<size_t>(mat.cols) * mat.rows);
  for (int r = 0; r < mat.rows; ++r) {
    std::copy(mat.ptr<uint8_t>(r), mat.ptr<uint8_t>(r) + mat.cols,
              image.pixels.begin() + static_cast<ptrdiff_t>(r) * mat.cols);
  }
  return image;
}

}  // namespace gvins::sim::render
