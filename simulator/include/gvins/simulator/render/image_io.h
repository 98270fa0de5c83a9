#pragma once
/// PNG/JPEG I/O for 8-bit grayscale images (OpenCV imgcodecs), for writing cam0/ frames and test textures.

#include <string>

#include "gvins/common/measurements.h"

namespace gvins::sim::render {

/// Writes an 8-bit grayscale PNG (lossless). Throws InputError naming the file if it cannot be written.
void writeGrayPng(const std::string& path, const GrayImage& image);

/// Reads any image OpenCV decodes (PNG, JPEG, PGM, ...) as 8-bit grayscale. Throws InputError naming the file.
GrayImage readGrayImage(const std::string& path);

}  // namespace gvins::sim::render
