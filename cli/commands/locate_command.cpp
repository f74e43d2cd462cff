#include "cli/commands/locate_command.h"

#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "cli/option_checks.h"
#include "cli/output_format.h"
#include "cli/scenario.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"
#include "perception/vision/calibration_file.h"
#include "perception/vision/object_appearance.h"
#include "perception/vision/palm_camera_localizer.h"
#include "perception/vision/stereo_localizer.h"

namespace kitchensim::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";

struct LocateOptions {
  std::string left, right, image;
  std::vector<std::string> calib;
  std::string pair_order = "detect";
  std::string object;
  std::string objects_file = (AssetsDirectory() / "perception" / "objects.yaml").string();
  std::string hsv;
  std::optional<double> size_m;
  std::string shape = "disc";
  std::string camera;
  double time_s = 0.0;
  std::string out;
};

std::string SizeText(const cv::Size& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

cv::Mat LoadImage(const std::string& path, const std::string& option) {
  if (!std::filesystem::exists(path)) {
    throw InputError(path, 0, option, "image file not found");
  }
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (image.empty()) {
    throw InputError(path, 0, option, "not an image OpenCV can read (PNG, JPEG, ...)");
  }
  return image;
}

void CheckImageSize(const cv::Mat& image, const std::string& path, const std::string& option,
                    const cv::Size& expected, const std::vector<std::string>& calib) {
  if (image.size() == expected) return;
  std::string files;
  for (const std::string& f : calib) files += (files.empty() ? "" : ", ") + f;
  throw InputError(path, 0, option,
                   "image is " + SizeText(image.size()) + " but the calibration " + files +
                       " has image_width x image_height " + SizeText(expected));
}

perception::StereoPairOrder PairOrder(const std::string& text) {
  if (text == "left-right") return perception::StereoPairOrder::kFirstIsLeft;
  if (text == "right-left") return perception::StereoPairOrder::kFirstIsRight;
  return perception::StereoPairOrder::kDetect;
}

// The colour range and, when known, the size of the object to find.
struct Target {
  std::string name;
  perception::ColourRange colour;
  std::optional<double> size_m;
};

Target ResolveTarget(const LocateOptions& options) {
  Target target;
  if (options.object.empty() && options.hsv.empty()) {
    throw InputError(kCommandLine, 0, "--object", "expected --object NAME or --hsv RANGE");
  }
  if (!options.object.empty()) {
    const perception::ObjectCatalogue catalogue =
        perception::ObjectCatalogue::Load(options.objects_file);
    const perception::ObjectAppearance& appearance = catalogue.Find(options.object);
    target.name = appearance.name;
    target.colour = appearance.colour;
    target.size_m = appearance.size_m;
  }
  if (!options.hsv.empty()) {
    target.colour = perception::ParseColourRange(options.hsv, kCommandLine, "--hsv");
    if (target.name.empty()) target.name = "hsv";
  }
  if (options.size_m) {
    if (!(*options.size_m > 0.0)) {
      throw InputError(kCommandLine, 0, "--size-m", "expected a positive diameter in metres");
    }
    target.size_m = options.size_m;
  }
  return target;
}

void Run(const LocateOptions& options, CommandContext& context) {
  if (!options.out.empty()) CheckOutputExtension(options.out, "--out", {".csv"}, "CSV");
  const bool stereo = !options.left.empty() || !options.right.empty();
  const bool mono = !options.image.empty();
  if (stereo == mono) {
    throw InputError(kCommandLine, 0, "--image",
                     "expected either --left and --right (stereo) or --image (single camera)");
  }
  if (stereo && (options.left.empty() || options.right.empty())) {
    throw InputError(kCommandLine, 0, options.left.empty() ? "--left" : "--right",
                     "a stereo pair needs both --left and --right");
  }
  const Target target = ResolveTarget(options);

  perception::VisualEstimate estimate;
  const std::vector<std::filesystem::path> calib(options.calib.begin(), options.calib.end());
  perception::CalibrationOptions calibration;
  calibration.order = PairOrder(options.pair_order);
  if (stereo) {
    const cv::Mat left = LoadImage(options.left, "--left");
    const cv::Mat right = LoadImage(options.right, "--right");
    // a calibration without an image size (OpenCV's stereo_calib writes none) takes the images'
    calibration.image_size = left.size();
    std::vector<std::string> notes;
    perception::StereoCameraModel model =
        perception::LoadStereoCameraModel(calib, calibration, &notes);
    for (const std::string& note : notes) context.err << "kitchensim locate: " << note << "\n";
    CheckImageSize(left, options.left, "--left", model.left.size(), options.calib);
    CheckImageSize(right, options.right, "--right", model.right.size(), options.calib);
    const perception::StereoLocalizer localizer(std::move(model));
    estimate = localizer.Locate(left, right, target.colour, options.time_s);
    estimate.camera = "stereo";
  } else {
    if (!target.size_m) {
      throw InputError(kCommandLine, 0, "--size-m",
                       "a single camera needs the object's size: --size-m or a listed --object");
    }
    if (calib.size() != 1) {
      throw InputError(kCommandLine, 0, "--calib", "a single image takes one calibration file");
    }
    perception::PalmCameraLocalizerOptions localizer_options;
    if (options.shape == "sphere") {
      localizer_options.silhouette = perception::SilhouetteModel::kSphere;
    } else if (options.shape != "disc") {
      throw InputError(kCommandLine, 0, "--shape",
                       "expected disc or sphere, found " + options.shape);
    }
    const cv::Mat image = LoadImage(options.image, "--image");
    calibration.image_size = image.size();
    perception::CameraModel model = perception::LoadCameraModel(calib.front(), calibration);
    CheckImageSize(image, options.image, "--image", model.size(), options.calib);
    const perception::PalmCameraLocalizer localizer(std::move(model), localizer_options);
    estimate = localizer.Locate(image, target.colour, *target.size_m, options.time_s);
    // the row names the image it came from, not a camera of the simulated robot
    estimate.camera = std::filesystem::path(options.image).stem().string();
  }
  estimate.object = target.name;
  if (!options.camera.empty()) estimate.camera = options.camera;

  const std::string csv = CsvRow(perception::VisualEstimateCsvHeader()) +
                          CsvRow(perception::VisualEstimateCsvFields(estimate));
  if (options.out.empty()) {
    context.out << csv;
  } else {
    WriteFileAtomically(options.out, csv);
  }
  // not finding the object is a result, not an error: the row says detected = 0
}

}  // namespace

void AddLocateCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<LocateOptions>();
  CLI::App* command = app.add_subcommand(
      "locate",
      "Locate an object in a stereo pair or a single image with a calibration file; prints the\n"
      "estimate (camera frame, OpenCV optical: z forward, x right, y down; for a pair the left\n"
      "camera's) as CSV. Not finding the object is a result: a row with detected = 0.\n"
      "Exit codes: 0 located or not, 2 invalid input or an unwritable output, 1 internal error.");
  command->add_option("--left", options->left, "left image of a stereo pair (PNG, JPEG, ...)");
  command->add_option("--right", options->right, "right image of a stereo pair");
  command->add_option("--image", options->image, "a single camera's image");
  command
      ->add_option("--calib", options->calib,
                   "Calibration file(s), as the tools write them: OpenCV FileStorage YAML "
                   "(camera_matrix, distortion_coefficients with 4 to 14 terms; for a pair "
                   "*_left/*_right or M1 D1 M2 D2 with R and T), OpenCV's stereo_calib output "
                   "as two files (--calib intrinsics.yml --calib extrinsics.yml), or ROS "
                   "camera_info YAML (one per camera: --calib left.yaml --calib right.yaml). "
                   "Without an image size in the file, the images' is taken")
      ->required();
  command
      ->add_option("--pair-order", options->pair_order,
                   "Which of a stereo calibration's cameras is the left one: detect (from T, "
                   "in OpenCV's sense p_2 = R p_1 + T), left-right (camera 1 is left; T may "
                   "have either sign) or right-left")
      ->check(CLI::IsMember({"detect", "left-right", "right-left"}))
      ->capture_default_str();
  command->add_option("--object", options->object, "object name in the look table");
  command->add_option("--objects", options->objects_file, "the look table (YAML)")
      ->capture_default_str();
  command->add_option("--hsv", options->hsv,
                      "colour range h_lo,h_hi,s_min,s_max,v_min,v_max (hue in degrees, wraps "
                      "when h_lo > h_hi; others in [0, 1]) instead of the object's colour");
  command
      ->add_option("--size-m", options->size_m,
                   "object diameter [m] for a single camera (default: the look table's)")
      ->check(NumberIn("--size-m", 1e-3, 10, "m"));
  command
      ->add_option("--shape", options->shape,
                   "silhouette model for a single camera: disc or sphere")
      ->capture_default_str();
  command->add_option("--camera", options->camera,
                      "camera name for the CSV column (default: stereo for a pair, the image's "
                      "file name for a single image)");
  command->add_option("--time", options->time_s, "time stamp of the images [s]")
      ->check(NumberIn("--time", 0, 1e9, "s"))
      ->capture_default_str();
  command->add_option("--out", options->out,
                      "write the CSV here (.csv) instead of to standard output");
  command->callback([options, &context]() { Run(*options, context); });
}

}  // namespace kitchensim::cli
