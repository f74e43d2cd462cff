#include "cli/frame_options.h"

#include "common/input_error.h"

namespace kitchensim::cli {

void AddFrameOptions(CLI::App& command, FrameOptions& options) {
  command.add_option("--frames", options.frames,
                     "Write the frames these cameras delivered to perception as PNG files under "
                     "OUT/frames: CAMERA[,CAMERA...][@RATE] (e.g. head_left,palm@5Hz; without a "
                     "rate every frame), with each camera's frames.csv (time, pose)");
  command.add_flag("--frames-depth", options.depth,
                   "With --frames: also each frame's depth (16-bit PNG, millimetres, 0 = none)");
  command.add_flag("--frames-ids", options.ids,
                   "With --frames: also each frame's instance ids (16-bit PNG, node index + 1) "
                   "and OUT/frames/ids.csv, the legend of ids to node names");
  command.add_flag("--video", options.video,
                   "With --frames: also OUT/frames/CAMERA.mp4 when ffmpeg is on PATH (without "
                   "it: PNG frames only, said once)");
}

std::unique_ptr<FrameExporter> MakeFrameExporter(const FrameOptions& options,
                                                 const Scenario& scenario,
                                                 const std::filesystem::path& run_dir,
                                                 std::ostream& log) {
  if (options.frames.empty()) {
    for (const auto& [set, name] :
         {std::pair{options.depth, "--frames-depth"}, std::pair{options.ids, "--frames-ids"},
          std::pair{options.video, "--video"}}) {
      if (set) {
        throw InputError("<command line>", 0, name,
                         "needs --frames CAMERA[,CAMERA...] to say which cameras");
      }
    }
    return nullptr;
  }
  FrameRequest request = ParseFrameRequest(options.frames);
  request.depth = options.depth;
  request.ids = options.ids;
  request.video = options.video;
  return std::make_unique<FrameExporter>(std::move(request), scenario, run_dir / "frames", log);
}

std::string DescribeFrames(const FrameExporter* exporter) {
  if (!exporter) return "";
  std::string text;
  for (const auto& [camera, count] : exporter->counts()) {
    text += (text.empty() ? "" : ", ") + std::to_string(count) + " " + camera;
  }
  return ", frames (" + text + ") in " + exporter->folder().string();
}

}  // namespace kitchensim::cli
