#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "perception/vision/camera_model.h"

namespace kitchensim::perception {

/// Calibration files as the tools that make them write them, so that a real calibration drops
/// in unchanged.
///
/// OpenCV FileStorage YAML (XML and JSON too, by OpenCV's format detection; with or without
/// the `%YAML:1.0` directive):
///   single camera (OpenCV's `calibration` sample):
///     image_width, image_height: int             [px], > 0
///     camera_matrix: !!opencv-matrix 3x3         fx, fy > 0, last row 0 0 1 (also
///                                                cameraMatrix, K)
///     distortion_coefficients: !!opencv-matrix   4, 5, 8, 12 or 14 terms in a row or column,
///                                                OpenCV's order (also dist_coeffs, distCoeffs, D)
///   stereo pair:
///     camera_matrix_left, distortion_coefficients_left, camera_matrix_right,
///     distortion_coefficients_right, R, T        (the layout kitchensim writes), or
///     M1, D1, M2, D2 and R, T, R1, R2, P1, P2, Q in one file or across several: OpenCV's
///     stereo_calib sample writes intrinsics.yml (M1 D1 M2 D2) and extrinsics.yml (R T R1 R2
///     P1 P2 Q), without the image size; also K1/D1/K2/D2, cameraMatrix1/distCoeffs1/...
///     R, T: cv::stereoCalibrate's: p_2 = R p_1 + T [m] for camera 1 (M1) and camera 2 (M2).
///   `image_size: [w, h]` may stand for image_width and image_height; a file without a size
///   takes the images' (CalibrationOptions::image_size).
/// ROS camera_info YAML (camera_calibration_parsers): image_width, image_height,
///   camera_matrix / distortion_coefficients / rectification_matrix / projection_matrix as
///   {rows, cols, data}, distortion_model plumb_bob or rational_polynomial. A pair is two files
///   (left, right): R and T follow from the rectification matrices and the right projection's
///   Tx = -fx' * baseline.
/// A `distortion_model` other than plumb_bob, radtan or rational_polynomial (a fisheye file) is
/// rejected rather than misread. Other keys are ignored: calibration tools write many.

/// Which of a stereo calibration's two cameras is the left one.
enum class StereoPairOrder {
  /// From the geometry, taking T in OpenCV's sense (p_2 = R p_1 + T): camera 2 is right of
  /// camera 1 when its origin, -R^T T, lies along camera 1's +x; otherwise the pair is swapped
  /// (a calibration made with the images in the other order). A ROS pair: the file whose
  /// projection has Tx < 0 is the right camera.
  kDetect,
  /// Camera 1 is the left one. When T points the other way it is read in the other sign
  /// convention (T = the right camera's origin in the left frame, as some tools write it).
  kFirstIsLeft,
  /// Camera 2 is the left one (the files' order is right, left); T as for kFirstIsLeft.
  kFirstIsRight,
};

struct CalibrationOptions {
  /// The images' size, for a file that has none (OpenCV's stereo_calib writes none).
  std::optional<cv::Size> image_size;
  StereoPairOrder order = StereoPairOrder::kDetect;
};

/// @throws InputError naming the file, the line of the key (0 when the key is missing) and the
///         key, for an unreadable file, a missing key, a matrix of the wrong size, a non-positive
///         focal length or image size, a non-rotation R or a zero baseline.
CameraModel LoadCameraModel(const std::filesystem::path& path,
                            const CalibrationOptions& options = {});

/// A stereo calibration from one or more files (keys are looked up in each in turn; two ROS
/// camera_info files are a left and a right camera). `notes` receives what the user should
/// know: a detected swap of the pair, T read in the other sign convention, a baseline so long
/// that it looks like millimetres (kitchensim's unit is the metre).
/// @throws InputError as LoadCameraModel.
StereoCameraModel LoadStereoCameraModel(const std::vector<std::filesystem::path>& files,
                                        const CalibrationOptions& options = {},
                                        std::vector<std::string>* notes = nullptr);
StereoCameraModel LoadStereoCameraModel(const std::filesystem::path& path,
                                        const CalibrationOptions& options = {},
                                        std::vector<std::string>* notes = nullptr);

/// The FileStorage YAML text of a calibration (the single-camera and stereo layouts above;
/// distortion with as many terms as the model uses, at least 5).
std::string CameraModelToYaml(const CameraModel& model);
std::string StereoCameraModelToYaml(const StereoCameraModel& model);

/// Writes a calibration through an AtomicFile. @throws OutputError.
void SaveCameraModel(const std::filesystem::path& path, const CameraModel& model);
void SaveStereoCameraModel(const std::filesystem::path& path, const StereoCameraModel& model);

/// Checks a camera model built in code (focal lengths, principal point, size).
/// @throws InputError with `source` as the file name.
void ValidateCameraModel(const CameraModel& model, const std::string& source);

}  // namespace kitchensim::perception
