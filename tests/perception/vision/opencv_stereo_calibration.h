#pragma once

// A stereo calibration made the way OpenCV's stereo_calib sample makes one: chessboard corners
// seen by both cameras (here projected exactly from a known pair), cv::stereoCalibrate and
// cv::stereoRectify, written with cv::FileStorage under the sample's file and key names.

#include <filesystem>
#include <opencv2/core.hpp>

#include "perception/vision/camera_model.h"

namespace kitchensim::perception::testing {

/// cv::stereoCalibrate's and cv::stereoRectify's outputs, exactly as OpenCV returned them.
struct OpenCvStereoCalibration {
  cv::Size image_size;
  cv::Mat M1, D1, M2, D2, R, T, R1, R2, P1, P2, Q;
  double rms_px = 0.0;

  /// A deep copy: cv::Mat copies share their pixels, and assigning an expression to a copy
  /// writes into the original.
  OpenCvStereoCalibration Clone() const {
    OpenCvStereoCalibration c = *this;
    for (cv::Mat* m : {&c.M1, &c.D1, &c.M2, &c.D2, &c.R, &c.T, &c.R1, &c.R2, &c.P1, &c.P2, &c.Q}) {
      *m = m->clone();
    }
    return c;
  }
};

/// Calibrates `truth` from 20 views of a 9 x 6 chessboard (30 mm squares) 0.6 to 1.1 m in front
/// of it. `flags` as for cv::stereoCalibrate: CALIB_RATIONAL_MODEL gives 8 distortion terms,
/// with CALIB_THIN_PRISM_MODEL 12, with CALIB_TILTED_MODEL too 14.
OpenCvStereoCalibration CalibrateWithOpenCv(const StereoCameraModel& truth, int flags);

/// Writes intrinsics.yml (M1 D1 M2 D2) and extrinsics.yml (R T R1 R2 P1 P2 Q) into `dir` with
/// cv::FileStorage, as the stereo_calib sample does: no image size.
void WriteStereoCalibSampleFiles(const OpenCvStereoCalibration& c,
                                 const std::filesystem::path& dir);

}  // namespace kitchensim::perception::testing
