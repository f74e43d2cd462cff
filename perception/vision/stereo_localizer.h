#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <optional>

#include "perception/vision/camera_model.h"
#include "perception/vision/colour_blob_detector.h"
#include "perception/vision/image_part.h"
#include "perception/vision/tile_bounds.h"
#include "perception/vision/visual_estimate.h"

namespace kitchensim::perception {

struct StereoLocalizerOptions {
  /// 1-sigma noise of the disparity u_L - u_R in raw image pixels [px]; the covariance follows
  /// from it (sigma_z = z^2 sigma_d / (f b)), each image's centroid carrying sigma_d / sqrt(2).
  /// Rectification rescales the image; the noise is rescaled with it.
  double disparity_sigma_px = 0.5;
  double max_row_difference_px = 4.0;  ///< epipolar constraint after rectification
  double max_area_ratio = 2.0;         ///< matched blobs have similar areas (larger / smaller)
  double min_disparity_px = 1.0;       ///< farther than f b / 1 px is no measurement
  /// Nearer than this is no measurement [m] (a partner's disparity is at most f b / min_range_m):
  /// it bounds the columns of the right image a partner can be in. 0: no bound.
  double min_range_m = 0.0;
  WorkingRange good_range{0.4, 1.5};  ///< head stereo: the table from the head
  DetectorOptions detector;
};

/// Localises an object in a calibrated stereo pair: rectify both images (maps computed once per
/// calibration, in the constructor), detect the object's colour in both, pair the detections
/// that lie on the same rectified row with similar areas, and triangulate the centroids.
///
/// Each silhouette is triangulated along the ray that bisects the planes tangent to it at its
/// left and right (top and bottom) extremes, rather than through its centroid: for a ball or an
/// upright cylinder that ray passes through the object's centre, while perspective pushes the
/// centroid outwards by up to 2 px at 0.4 m (a bias of 4 mm in depth).
///
/// The estimate's p_CO and covariance are in the left camera's frame C (OpenCV optical, before
/// rectification), camera name "head_stereo" unless set otherwise by the caller.
class StereoLocalizer {
 public:
  /// @throws InputError (source "<stereo calibration>") when the model cannot be rectified.
  explicit StereoLocalizer(StereoCameraModel model, StereoLocalizerOptions options = {});

  /// @param left, right 8-bit BGR images of the calibration's size.
  /// @param p_C_expected where the object is expected, in the left camera's frame C [m]: among
  ///        several matched detections the one nearest its image is taken (default: the largest).
  /// @throws std::invalid_argument when an image's size or type does not match the calibration.
  VisualEstimate Locate(const cv::Mat& left, const cv::Mat& right, const ColourRange& colour,
                        double time_s = 0.0,
                        const std::optional<Eigen::Vector3d>& p_C_expected = std::nullopt) const;
  /// Locate on a whole left image and, of the right image, only what pairing can read: nothing
  /// when the left image has no detection, else the epipolar band of each left detection in
  /// Locate's order until one has a partner. `right_raw(rect)` returns a part of the raw right
  /// image that holds `rect` (it may render it on demand). When a band cannot tell (a region cut
  /// by its edge), it is widened (Widened) and, when that cannot tell either, the whole right
  /// image is asked for and paired as Locate does. The estimate is Locate's on the whole images.
  VisualEstimate LocateInBands(const cv::Mat& left,
                               const std::function<ImagePart(const cv::Rect& raw)>& right_raw,
                               const ColourRange& colour, double time_s,
                               const std::optional<Eigen::Vector3d>& p_C_expected) const;

  /// The rectified image of the left (0) or right (1) camera.
  cv::Mat Rectify(const cv::Mat& image, int camera) const;

  // --- windows: the same estimate from parts of the images (a camera's windows) -------------

  /// The rectified left pixel of a point p_C in the left camera's frame C; nothing when it is
  /// not in front of the camera.
  std::optional<cv::Point2d> RectifiedPixel(const Eigen::Vector3d& p_C) const;
  /// The raw pixels of camera 0 (left) or 1 (right) that rectifying the rectified pixels
  /// `rectified` reads (bilinear neighbours with a pixel to spare), clipped to the image.
  cv::Rect RawWindowFor(const cv::Rect& rectified, int camera) const;
  /// Rectifies part of a raw image: the rectified pixels `rectified`, bit for bit as Rectify on
  /// the whole image. @pre raw.rect() contains RawWindowFor(rectified, camera).
  ImagePart RectifyPart(const ImagePart& raw, const cv::Rect& rectified, int camera) const;

  /// The left image's half of a located object, found in a part of the left image.
  struct LeftSighting {
    Blob blob;                ///< in rectified left pixels
    cv::Rect right_band;      ///< rectified right pixels where its partner must lie
    double illumination = 0;  ///< mean brightness around it (QualityFeatures::illumination)
  };
  /// The first step of Locate on parts: the left detection that Locate on whole images pairs
  /// first, found in `left_rect` (a part of the rectified left image), and the band of the right
  /// image its partner must be in: its epipolar rows with max_row_difference_px and the blob's
  /// height to spare, the columns of positive disparity up to f b / min_range_m. Nothing when the
  /// part cannot tell (as PalmCameraLocalizer::LocateInPart: regions cut by inner edges, the
  /// expected pixel outside, nothing detected, a nearer region possible beyond an edge, the
  /// illumination window outside the part).
  std::optional<LeftSighting> LocateLeftInPart(const ImagePart& left_rect,
                                               const ColourRange& colour,
                                               const Eigen::Vector3d& p_C_expected) const;
  /// The part of an image to try after `part` could not tell because regions crossed its edges
  /// `cut` (ColourBlobDetector::DetectInPart): `part` grown to the image's top past a crossed
  /// top edge and to its bottom past a crossed bottom edge. A taller part keeps its other edges'
  /// pixels, so it tells unless its new left or right pixels are cut. Nothing when a region
  /// crossed a left or right edge (every taller part of those columns has it on its edge too) or
  /// nothing was crossed: only the whole image tells.
  static std::optional<cv::Rect> Widened(const cv::Rect& part, const CutEdges& cut,
                                         const cv::Size& image_size);
  /// The second step: the partner of `left` in `right_rect` (a part of the rectified right
  /// image that holds left.right_band, widened when a region crossed the band) and
  /// the estimate Locate gives on whole images, with features.illumination_image NaN. Nothing when
  /// the part cannot tell (`cut`, when not null, then says the edges that regions crossed) or has
  /// no partner.
  std::optional<VisualEstimate> LocateRightInPart(const LeftSighting& left,
                                                  const ImagePart& right_rect,
                                                  const ColourRange& colour, double time_s,
                                                  CutEdges* cut = nullptr) const;

  const StereoCameraModel& model() const { return model_; }
  /// Rectified focal length [px] and baseline [m].
  double rectified_focal_px() const { return P1_(0, 0); }
  double baseline_m() const { return baseline_m_; }
  /// The largest disparity a partner may have, f b / min_range_m [px] (infinite: no bound).
  double max_disparity_px() const;

 private:
  /// The rectified right pixels where a partner of left blob `l` must lie (LeftSighting).
  void SetRightBand(const Blob& l, const cv::Size& image_size, LeftSighting* out) const;
  /// The left image's half of Locate: its rectified image, its detections in Locate's order
  /// and the estimate when none is paired (not detected, with the image's brightness).
  struct LeftDetections {
    cv::Mat rectified;
    std::vector<Blob> blobs;
    VisualEstimate none;
  };
  LeftDetections DetectLeft(const cv::Mat& left, const ColourRange& colour, double time_s,
                            const std::optional<Eigen::Vector3d>& p_C_expected) const;
  /// The estimate of left blob `l` paired with right blob `r`.
  VisualEstimate Paired(const LeftDetections& left, const Blob& l, const Blob& r,
                        double time_s) const;
  /// The first left detection with a partner in the whole right image, or left.none.
  VisualEstimate PairWhole(const LeftDetections& left, const cv::Mat& right,
                           const ColourRange& colour, double time_s) const;
  StereoCameraModel model_;
  StereoLocalizerOptions options_;
  ColourBlobDetector detector_;
  cv::Matx33d R1_;  // left camera frame -> rectified left frame
  cv::Matx34d P1_, P2_;
  double baseline_m_ = 0.0;
  cv::Mat map_left_x_, map_left_y_, map_right_x_, map_right_y_;
  // the maps' bounds over windows (RawWindowFor): x and y of the left, then of the right camera
  TileBounds bounds_[4];

  const Blob* Partner(const Blob& left, const std::vector<Blob>& right_blobs) const;
  VisualEstimate Triangulate(const Blob& left, const Blob& right, double illumination,
                             double time_s) const;
};

namespace internal {
/// The pixel of the bisector ray of a blob's silhouette in a pinhole image with focal length f
/// and principal point (cx, cy) [px].
cv::Point2d SilhouetteCentrePixel(const Blob& blob, double f, double cx, double cy);
}  // namespace internal

}  // namespace kitchensim::perception
