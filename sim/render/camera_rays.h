#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "perception/vision/camera_model.h"

namespace kitchensim::sim {

/// The ray through every pixel of a camera, computed once per camera model (undistortion is the
/// costly, iterative part of rendering a frame and does not change between frames).
///
/// Directions are in the camera's optical frame C (z forward, x right, y down) and are not unit
/// length: each is (x_n, y_n, 1) with (x_n, y_n) the pixel's undistorted normalised coordinates,
/// so a hit at ray parameter t lies at depth z_C = t along the optical axis (OpenCV's depth).
///
/// They are stored by tile of kTile x kTile pixels on the image's grid, the renderer's ray
/// packets: a tile's 16 x_n, then its 16 y_n, pixels in row-major order within the tile, tiles
/// in row-major order. A packet then reads 128 contiguous bytes, where rows of the whole image
/// would be four streams 12 bytes a pixel apart; in an episode the three cameras' tables no
/// longer fit in L2 beside the scene, and the renderer stalled on them.
class CameraRays {
 public:
  static constexpr int kTile = 4;

  /// @throws InputError (source "<camera model>") for a model with a non-positive size or focal
  ///         length.
  explicit CameraRays(const perception::CameraModel& model);

  const perception::CameraModel& model() const { return model_; }
  int width_px() const { return model_.width_px; }
  int height_px() const { return model_.height_px; }
  long pixel_count() const { return static_cast<long>(model_.width_px) * model_.height_px; }
  /// Direction of pixel (u, v) in C. @pre 0 <= u < width_px, 0 <= v < height_px.
  Eigen::Vector3f d_C(int u, int v) const {
    const std::size_t x = XIndex(u, v);
    return {tiles_[x], tiles_[x + kTile * kTile], 1.0f};
  }
  /// The tile whose top-left pixel is (u0, v0): 16 x_n, then 16 y_n; lanes beyond the image
  /// hold 0. @pre u0 and v0 are multiples of kTile inside the image.
  const float* Tile(int u0, int v0) const { return &tiles_[XIndex(u0, v0)]; }

 private:
  // where pixel (u, v)'s x_n is in tiles_ (its y_n is kTile * kTile further on)
  std::size_t XIndex(int u, int v) const {
    const std::size_t tile =
        static_cast<std::size_t>(v / kTile) * tiles_x_ + static_cast<std::size_t>(u / kTile);
    return 2 * kTile * kTile * tile + static_cast<std::size_t>((v % kTile) * kTile + u % kTile);
  }

  perception::CameraModel model_;
  std::size_t tiles_x_ = 0;  // tiles per row of tiles
  std::vector<float> tiles_;
};

}  // namespace kitchensim::sim
