#include "cli/image_files.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/atomic_file.h"

namespace kitchensim::cli {

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    throw std::runtime_error("OpenCV cannot encode a " + std::to_string(image.cols) + "x" +
                             std::to_string(image.rows) + " image as PNG");
  }
  WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

cv::Mat DepthMillimetres(const cv::Mat& depth_C) {
  cv::Mat out(depth_C.size(), CV_16U);
  for (int v = 0; v < depth_C.rows; ++v) {
    for (int u = 0; u < depth_C.cols; ++u) {
      const double mm = std::round(1000.0 * depth_C.at<float>(v, u));
      out.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::clamp(mm, 0.0, 65535.0));
    }
  }
  return out;
}

cv::Mat IdsPlusOne(const cv::Mat& ids) {
  cv::Mat out(ids.size(), CV_16U);
  for (int v = 0; v < ids.rows; ++v) {
    for (int u = 0; u < ids.cols; ++u) {
      out.at<std::uint16_t>(v, u) =
          static_cast<std::uint16_t>(std::clamp(ids.at<int>(v, u) + 1, 0, 65535));
    }
  }
  return out;
}

}  // namespace kitchensim::cli
