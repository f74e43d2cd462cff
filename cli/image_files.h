#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

namespace kitchensim::cli {

/// Encodes an image as PNG and writes it through an AtomicFile. 8-bit images keep their
/// channels (B, G, R for colour), 16-bit ones their values.
/// @throws OutputError when the file cannot be written.
void WritePng(const std::filesystem::path& path, const cv::Mat& image);

/// A depth image (CV_32F metres along z_C, 0 where nothing is hit) as 16-bit millimetres,
/// rounded and clamped to [0, 65535]: what depth PNGs hold.
cv::Mat DepthMillimetres(const cv::Mat& depth_C);

/// An instance-id image (CV_32S scene node index, -1 for nothing) as 16-bit node index + 1,
/// so that 0 is nothing hit.
cv::Mat IdsPlusOne(const cv::Mat& ids);

}  // namespace kitchensim::cli
