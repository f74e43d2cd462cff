#include "cli/frame_export.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/external_program.h"
#include "cli/image_files.h"
#include "cli/task_episode.h"
#include "cli/trace_columns.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"

namespace kitchensim::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";

std::string FrameStem(std::uint64_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06llu", static_cast<unsigned long long>(index));
  return name;
}

double ParseRate(const std::string& text) {
  std::string number = text;
  for (const char* unit : {"Hz", "hz", "HZ"}) {
    const std::string u(unit);
    if (number.size() > u.size() && number.compare(number.size() - u.size(), u.size(), u) == 0) {
      number.resize(number.size() - u.size());
      break;
    }
  }
  try {
    std::size_t used = 0;
    const double rate = std::stod(number, &used);
    if (used == number.size() && std::isfinite(rate) && rate > 0) return rate;
  } catch (const std::exception&) {
  }
  throw InputError(kCommandLine, 0, "--frames",
                   "expected a positive rate after '@' (such as 5Hz), found '" + text + "'");
}

std::vector<std::string> FramesCsvHeader() {
  std::vector<std::string> header = {"frame", "time_s",     "delivery_time_s",
                                     "file",  "depth_file", "ids_file"};
  for (const std::string& c : PoseColumnNames("camera")) header.push_back(c);
  return header;
}

}  // namespace

FrameRequest ParseFrameRequest(const std::string& text) {
  FrameRequest request;
  std::string names = text;
  if (const std::size_t at = text.find('@'); at != std::string::npos) {
    names = text.substr(0, at);
    request.rate_hz = ParseRate(text.substr(at + 1));
  }
  std::stringstream list(names);
  std::string name;
  while (std::getline(list, name, ',')) {
    if (name.empty()) {
      throw InputError(kCommandLine, 0, "--frames",
                       "expected camera names separated by commas, found '" + text + "'");
    }
    request.cameras.push_back(name);
  }
  if (request.cameras.empty()) {
    throw InputError(kCommandLine, 0, "--frames", "expected at least one camera name");
  }
  return request;
}

FrameExporter::FrameExporter(FrameRequest request, const Scenario& scenario,
                             std::filesystem::path folder, std::ostream& log)
    : request_(std::move(request)), scenario_(scenario), folder_(std::move(folder)), log_(log) {
  if (!scenario.task) {
    throw InputError(kCommandLine, 0, "--frames",
                     "the scenario " + scenario.file.string() +
                         " has no task: its cameras deliver no frames (only a task's "
                         "perception reads them)");
  }
  // the cameras the task's sense stage samples: the ones its resources name
  const sim::SensorSuiteSpec sensors = TaskEpisode::SensorsFor(scenario);
  for (const std::string& name : request_.cameras) {
    const sim::CameraSpec* spec = nullptr;
    std::string known;
    for (const sim::CameraSpec& c : sensors.cameras) {
      known += (known.empty() ? "" : ", ") + c.name;
      if (c.name == name) spec = &c;
    }
    if (!spec) {
      throw InputError(kCommandLine, 0, "--frames",
                       "no camera '" + name +
                           "' that the scenario's task perceives with (its cameras: " +
                           (known.empty() ? "none" : known) + ")");
    }
    if (request_.rate_hz && *request_.rate_hz > spec->rate_hz + 1e-9) {
      std::ostringstream m;
      m << "expected at most " << name << "'s own rate of " << spec->rate_hz << " Hz, found "
        << *request_.rate_hz << " Hz";
      throw InputError(kCommandLine, 0, "--frames", m.str());
    }
    Camera camera;
    camera.rate_hz = request_.rate_hz.value_or(spec->rate_hz);
    cameras_[name] = camera;
    counts_[name] = 0;
  }
  CreateOutputFolder(folder_);
  RemoveStaleTemporaryFiles(folder_);
}

void FrameExporter::Deliver(const sim::CameraFrame& frame) {
  const auto it = cameras_.find(frame.camera);
  if (it == cameras_.end()) return;
  Camera& camera = it->second;
  // the first frame at or after each slot of the requested rate
  if (frame.time_s < camera.next_slot_s - 1e-9) return;
  camera.next_slot_s = (std::floor(frame.time_s * camera.rate_hz + 1e-9) + 1.0) / camera.rate_hz;

  const std::filesystem::path dir = folder_ / frame.camera;
  const std::string stem = FrameStem(frame.index);
  const std::string file = stem + ".png";
  WritePng(dir / file, frame.bgr);
  std::string depth_file, ids_file;
  if (request_.depth) {
    depth_file = stem + "_depth.png";
    WritePng(dir / depth_file, DepthMillimetres(frame.depth_C));
  }
  if (request_.ids) {
    ids_file = stem + "_ids.png";
    WritePng(dir / ids_file, IdsPlusOne(frame.ids));
  }
  std::vector<std::string> row = {std::to_string(frame.index),
                                  FormatDouble(frame.time_s),
                                  FormatDouble(frame.delivery_time_s),
                                  file,
                                  depth_file,
                                  ids_file};
  const Eigen::Quaterniond q(frame.X_WA.linear());
  for (const double v : {frame.X_WA.translation().x(), frame.X_WA.translation().y(),
                         frame.X_WA.translation().z(), q.w(), q.x(), q.y(), q.z()}) {
    row.push_back(FormatDouble(v));
  }
  camera.index_csv += CsvRow(row);
  camera.files.push_back((dir / file).string());
  camera.times_s.push_back(frame.time_s);
  ++counts_[frame.camera];
}

void FrameExporter::Finish() {
  for (const auto& [name, camera] : cameras_) {
    WriteFileAtomically(folder_ / name / "frames.csv",
                        CsvRow(FramesCsvHeader()) + camera.index_csv);
  }
  if (request_.ids) {
    std::string legend = CsvRow({"id", "node"});
    const sim::Scene& scene = *scenario_.scene;
    for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
      legend += CsvRow({std::to_string(i + 1), scene.node(i).name});
    }
    WriteFileAtomically(folder_ / "ids.csv", legend);
  }
  if (!request_.video) return;
  if (!FindOnPath("ffmpeg")) {
    log_ << "kitchensim: ffmpeg is not on PATH: PNG frames only, no video\n";
    return;
  }
  for (const auto& [name, camera] : cameras_) {
    if (!camera.files.empty()) WriteVideo(name, camera);
  }
}

void FrameExporter::WriteVideo(const std::string& name, const Camera& camera) {
  // ffmpeg's concat demuxer places each frame at its own time, so dropped or lost frames keep
  // the video's clock; the list is a scratch file that is never committed
  AtomicFile list(folder_ / (name + "_frames.txt"));
  for (std::size_t k = 0; k < camera.files.size(); ++k) {
    const double duration = k + 1 < camera.times_s.size()
                                ? camera.times_s[k + 1] - camera.times_s[k]
                                : 1.0 / camera.rate_hz;
    list.stream() << "file '" << std::filesystem::absolute(camera.files[k]).string() << "'\n"
                  << "duration " << FormatDouble(duration) << "\n";
  }
  list.stream().flush();
  AtomicFile video(folder_ / (name + ".mp4"));
  // one thread and bit-exact flags: the same frames give the same bytes
  const ProgramResult r = RunProgram(*FindOnPath("ffmpeg"), {"-nostdin",
                                                             "-hide_banner",
                                                             "-loglevel",
                                                             "error",
                                                             "-y",
                                                             "-f",
                                                             "concat",
                                                             "-safe",
                                                             "0",
                                                             "-i",
                                                             list.temporary_path().string(),
                                                             "-fps_mode",
                                                             "vfr",
                                                             "-c:v",
                                                             "libx264",
                                                             "-preset",
                                                             "medium",
                                                             "-crf",
                                                             "18",
                                                             "-pix_fmt",
                                                             "yuv420p",
                                                             "-threads",
                                                             "1",
                                                             "-fflags",
                                                             "+bitexact",
                                                             "-flags:v",
                                                             "+bitexact",
                                                             "-f",
                                                             "mp4",
                                                             video.temporary_path().string()});
  if (r.exit_code != 0) {
    throw OutputError(video.path(), "ffmpeg exited with " + std::to_string(r.exit_code) + ": " +
                                        r.error_output.substr(0, r.error_output.find('\n')));
  }
  video.Commit();
}

}  // namespace kitchensim::cli
