#pragma once

#include <filesystem>
#include <string>

#include "perception/vision/camera_model.h"

namespace kitchensim::perception {

/// Calibration files in OpenCV FileStorage YAML, exactly as cv::FileStorage writes them, so that
/// the output of OpenCV's calibration tools drops in.
///
/// Single camera (the layout of OpenCV's `calibration` sample):
///   image_width: int, image_height: int            [px], > 0
///   camera_matrix: !!opencv-matrix 3x3             fx, fy > 0, last row 0 0 1
///   distortion_coefficients: !!opencv-matrix       1x4, 1x5 (or 5x1); 1x8/12/14 are accepted
///                                                  when the terms past k3 are zero
/// Stereo pair (the layout we write; `image_width`/`image_height` as above, both cameras alike):
///   camera_matrix_left, distortion_coefficients_left,
///   camera_matrix_right, distortion_coefficients_right,
///   R: 3x3 rotation, T: 3x1 [m]                    cv::stereoCalibrate's R and T (p_R = R p_L + T)
/// Read as well: OpenCV's stereo_calib sample keys M1, D1, M2, D2 (intrinsics.yml and
/// extrinsics.yml concatenated into one file), and K1/D1/K2/D2, cameraMatrix1/distCoeffs1/...;
/// `image_size: [w, h]` in place of image_width and image_height. Other keys (R1, P1, Q,
/// avg_reprojection_error, ...) are ignored: calibration tools write many.
///
/// A `distortion_model` key (ROS-style files) must say plumb_bob (or radtan,
/// rational_polynomial): a fisheye file is rejected rather than misread.
/// A file without the `%YAML:1.0` directive is read as well; XML and JSON FileStorage files are
/// read by OpenCV's format detection.

/// @throws InputError naming the file, the line of the key (0 when the key is missing) and the
///         key, for an unreadable file, a missing key, a matrix of the wrong size, a non-positive
///         focal length or image size, a non-rotation R or a zero baseline.
CameraModel LoadCameraModel(const std::filesystem::path& path);
/// @throws InputError as LoadCameraModel.
StereoCameraModel LoadStereoCameraModel(const std::filesystem::path& path);

/// The FileStorage YAML text of a calibration (the single-camera and stereo layouts above).
std::string CameraModelToYaml(const CameraModel& model);
std::string StereoCameraModelToYaml(const StereoCameraModel& model);

/// Writes a calibration atomically. @throws std::runtime_error on an I/O failure.
void SaveCameraModel(const std::filesystem::path& path, const CameraModel& model);
void SaveStereoCameraModel(const std::filesystem::path& path, const StereoCameraModel& model);

/// Checks a camera model built in code (focal lengths, principal point, size).
/// @throws InputError with `source` as the file name.
void ValidateCameraModel(const CameraModel& model, const std::string& source);

}  // namespace kitchensim::perception
