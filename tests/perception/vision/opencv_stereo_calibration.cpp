#include "tests/perception/vision/opencv_stereo_calibration.h"

#include <opencv2/calib3d.hpp>
#include <vector>

namespace kitchensim::perception::testing {

OpenCvStereoCalibration CalibrateWithOpenCv(const StereoCameraModel& truth, int flags) {
  OpenCvStereoCalibration c;
  c.image_size = truth.left.size();
  std::vector<cv::Point3f> board;
  for (int row = 0; row < 6; ++row) {
    for (int col = 0; col < 9; ++col) board.emplace_back(0.03f * col, 0.03f * row, 0.0f);
  }
  std::vector<std::vector<cv::Point3f>> objects;
  std::vector<std::vector<cv::Point2f>> left_points, right_points;
  auto inside = [&](const std::vector<cv::Point2d>& px) {
    for (const auto& p : px) {
      if (p.x < 5 || p.y < 5 || p.x > c.image_size.width - 5 || p.y > c.image_size.height - 5) {
        return false;
      }
    }
    return true;
  };
  // boards tilted up to 0.45 rad about both axes, spread over the shared field of view
  for (int view = 0; view < 40 && objects.size() < 20; ++view) {
    const double ax = 0.45 * std::sin(1.3 * view), ay = 0.45 * std::cos(0.7 * view);
    const cv::Vec3d rvec(ax, ay, 0.1 * std::sin(2.1 * view));
    const double z = 0.6 + 0.5 * (view % 5) / 4.0;
    const cv::Vec3d tvec(-0.12 + 0.06 * std::sin(0.9 * view), -0.08 + 0.04 * std::cos(1.7 * view),
                         z);
    std::vector<cv::Point3d> in_left;
    cv::Matx33d R_LB;
    cv::Rodrigues(rvec, R_LB);
    for (const auto& p : board)
      in_left.push_back(cv::Point3d(R_LB * cv::Vec3d(p.x, p.y, p.z) + tvec));
    std::vector<cv::Point2d> l, r;
    cv::projectPoints(in_left, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), truth.left.K,
                      truth.left.DistortionCoefficients(), l);
    cv::Vec3d r_RL;
    cv::Rodrigues(truth.R, r_RL);
    cv::projectPoints(in_left, r_RL, truth.T, truth.right.K, truth.right.DistortionCoefficients(),
                      r);
    if (!inside(l) || !inside(r)) continue;
    objects.push_back(board);
    left_points.emplace_back(l.begin(), l.end());
    right_points.emplace_back(r.begin(), r.end());
  }
  // the sample's start: each camera's matrix from the views, then both refined together
  c.M1 = cv::initCameraMatrix2D(objects, left_points, c.image_size, 0);
  c.M2 = cv::initCameraMatrix2D(objects, right_points, c.image_size, 0);
  cv::Mat E, F;
  c.rms_px = cv::stereoCalibrate(
      objects, left_points, right_points, c.M1, c.D1, c.M2, c.D2, c.image_size, c.R, c.T, E, F,
      flags | cv::CALIB_USE_INTRINSIC_GUESS,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12));
  cv::stereoRectify(c.M1, c.D1, c.M2, c.D2, c.image_size, c.R, c.T, c.R1, c.R2, c.P1, c.P2, c.Q,
                    cv::CALIB_ZERO_DISPARITY, 1, c.image_size);
  return c;
}

void WriteStereoCalibSampleFiles(const OpenCvStereoCalibration& c,
                                 const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  cv::FileStorage fs((dir / "intrinsics.yml").string(), cv::FileStorage::WRITE);
  fs << "M1" << c.M1 << "D1" << c.D1 << "M2" << c.M2 << "D2" << c.D2;
  fs.release();
  fs.open((dir / "extrinsics.yml").string(), cv::FileStorage::WRITE);
  fs << "R" << c.R << "T" << c.T << "R1" << c.R1 << "R2" << c.R2 << "P1" << c.P1 << "P2" << c.P2
     << "Q" << c.Q;
  fs.release();
}

}  // namespace kitchensim::perception::testing
