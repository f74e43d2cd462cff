#include "cli/commands/locate_command.h"

#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "cli/option_checks.h"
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
  std::string left, right, image, calib;
  std::string object;
  std::string objects_file = KITCHENSIM_ASSETS_DIR "/perception/objects.yaml";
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

cv::Mat LoadImage(const std::string& path, const std::string& option, const cv::Size& expected,
                  const std::string& calib) {
  if (!std::filesystem::exists(path)) {
    throw InputError(path, 0, option, "image file not found");
  }
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (image.empty()) {
    throw InputError(path, 0, option, "not an image OpenCV can read (PNG, JPEG, ...)");
  }
  if (image.size() != expected) {
    throw InputError(path, 0, option,
                     "image is " + SizeText(image.size()) + " but the calibration " + calib +
                         " has image_width x image_height " + SizeText(expected));
  }
  return image;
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
  if (stereo) {
    perception::StereoCameraModel model = perception::LoadStereoCameraModel(options.calib);
    const cv::Mat left = LoadImage(options.left, "--left", model.left.size(), options.calib);
    const cv::Mat right = LoadImage(options.right, "--right", model.right.size(), options.calib);
    const perception::StereoLocalizer localizer(std::move(model));
    estimate = localizer.Locate(left, right, target.colour, options.time_s);
  } else {
    if (!target.size_m) {
      throw InputError(kCommandLine, 0, "--size-m",
                       "a single camera needs the object's size: --size-m or a listed --object");
    }
    perception::PalmCameraLocalizerOptions localizer_options;
    if (options.shape == "sphere") {
      localizer_options.silhouette = perception::SilhouetteModel::kSphere;
    } else if (options.shape != "disc") {
      throw InputError(kCommandLine, 0, "--shape",
                       "expected disc or sphere, found " + options.shape);
    }
    perception::CameraModel model = perception::LoadCameraModel(options.calib);
    const cv::Mat image = LoadImage(options.image, "--image", model.size(), options.calib);
    const perception::PalmCameraLocalizer localizer(std::move(model), localizer_options);
    estimate = localizer.Locate(image, target.colour, *target.size_m, options.time_s);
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
      "Locate an object in a stereo pair or a single image with an OpenCV calibration file; "
      "prints the estimate (camera frame, OpenCV optical: z forward, x right, y down) as CSV");
  command->add_option("--left", options->left, "left image of a stereo pair (PNG, JPEG, ...)");
  command->add_option("--right", options->right, "right image of a stereo pair");
  command->add_option("--image", options->image, "a single camera's image");
  command
      ->add_option("--calib", options->calib,
                   "OpenCV FileStorage YAML: camera_matrix, distortion_coefficients, "
                   "image_width, image_height; for a pair *_left, *_right, R and T")
      ->required();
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
  command->add_option("--camera", options->camera, "camera name for the CSV column");
  command->add_option("--time", options->time_s, "time stamp of the images [s]")
      ->check(NumberIn("--time", 0, 1e9, "s"))
      ->capture_default_str();
  command->add_option("--out", options->out, "write the CSV here instead of to standard output");
  command->callback([options, &context]() { Run(*options, context); });
}

}  // namespace kitchensim::cli
