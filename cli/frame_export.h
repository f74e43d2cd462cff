#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/frame_sink.h"
#include "cli/scenario.h"

namespace kitchensim::cli {

/// What `--frames` asks for. Text form: CAMERA[,CAMERA...][@RATE], RATE in Hz with an optional
/// `Hz` (`head_left,palm@5Hz`): the cameras' delivered frames, every one or at most RATE per
/// second per camera (the first frame at or after each 1/RATE slot).
struct FrameRequest {
  std::vector<std::string> cameras;
  std::optional<double> rate_hz;
  bool depth = false;  ///< also the ground-truth depth, 16-bit PNG in mm
  bool ids = false;    ///< also the instance ids, 16-bit PNG of node index + 1
  bool video = false;  ///< also one MP4 video per camera when ffmpeg is on PATH
};

/// @throws InputError (`<command line>`, `--frames`) for an empty name or a malformed rate.
FrameRequest ParseFrameRequest(const std::string& text);

/// Writes the frames an episode's cameras deliver to perception, exactly as delivered, under
/// a folder (a run's `frames/`):
///   CAMERA/NNNNNN.png        frame k (taken at k / the camera's rate), 8-bit colour
///   CAMERA/NNNNNN_depth.png  with depth: 16-bit, millimetres along the optical axis, 0 = none
///   CAMERA/NNNNNN_ids.png    with ids: 16-bit, scene node index + 1, 0 = nothing hit
///   CAMERA/frames.csv        one row per written frame: frame, time_s, delivery_time_s, the
///                            files, and the pose the frame was rendered from (camera_x_m ...
///                            camera_qz): the camera's actual pose X_WA, its calibrated pose
///                            with its calibration error (CameraSpec::calibration)
///   ids.csv                  with ids: id, node (the legend of the id images)
///   CAMERA.mp4               with video and ffmpeg on PATH: the frames at their times (H.264)
/// Every file goes through an AtomicFile; the same episode writes the same bytes.
class FrameExporter : public FrameSink {
 public:
  /// @param log where the one note about a missing ffmpeg goes.
  /// @throws InputError for a camera the scenario has no frames from (it needs a task, which
  ///         owns the cameras) or a rate above a camera's own.
  FrameExporter(FrameRequest request, const Scenario& scenario, std::filesystem::path folder,
                std::ostream& log);

  void Deliver(const sim::CameraFrame& frame) override;

  /// Writes the index files (frames.csv, ids.csv) and the videos. @throws OutputError.
  void Finish();

  /// Frames written so far, per camera.
  const std::map<std::string, int>& counts() const { return counts_; }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  struct Camera {
    double rate_hz = 0.0;
    double next_slot_s = 0.0;
    std::string index_csv;           // frames.csv's rows so far
    std::vector<std::string> files;  // colour frames, in order
    std::vector<double> times_s;     // their times
  };
  void WriteVideo(const std::string& name, const Camera& camera);

  FrameRequest request_;
  const Scenario& scenario_;
  std::filesystem::path folder_;
  std::ostream& log_;
  std::map<std::string, Camera> cameras_;
  std::map<std::string, int> counts_;
};

}  // namespace kitchensim::cli
