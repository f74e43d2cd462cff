// `kitchensim locate` run in-process through cli::RunCommandLine on PNGs and calibration files
// written to a temporary folder.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "cli/app.h"
#include "common/csv.h"
#include "common/random.h"
#include "perception/vision/calibration_file.h"
#include "perception/vision/object_appearance.h"
#include "perception/vision/stereo_localizer.h"
#include "tests/perception/vision/opencv_stereo_calibration.h"
#include "tests/perception/vision/synthetic_images.h"

namespace kitchensim::perception {
namespace {

using testing::SyntheticImage;
using testing::SyntheticProp;

const std::string kObjects = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/perception/objects.yaml";

int RunCli(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
  args.insert(args.begin(), "kitchensim");
  std::ostringstream o, e;
  const int code = cli::RunCommandLine(args, o, e);
  if (out) *out = o.str();
  if (err) *err = e.str();
  return code;
}

// The CSV's one data row as column -> text.
std::map<std::string, std::string> ParseRow(const std::string& csv) {
  std::istringstream in(csv);
  std::string header, row, extra;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_FALSE(std::getline(in, extra) && !extra.empty()) << "more than one row";
  const std::vector<std::string> names = SplitCsvRow(header), values = SplitCsvRow(row);
  EXPECT_EQ(names.size(), values.size());
  std::map<std::string, std::string> out;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) out[names[i]] = values[i];
  return out;
}

class LocateCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("kitchensim_locate_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
    stereo_ = testing::HeadStereoModel();
    palm_ = testing::PalmCameraModel();
    SaveStereoCameraModel(Path("stereo.yml"), stereo_);
    SaveCameraModel(Path("palm.yml"), palm_);

    RandomStream rng(77);
    SyntheticImage left(stereo_.left, rng), right(stereo_.right, rng);
    SyntheticProp ball;
    ball.p_CO = p_LO_;
    left.DrawProp(ball);
    ball.p_CO = stereo_.R * p_LO_ + stereo_.T;
    right.DrawProp(ball);
    cv::imwrite(Path("left.png"), left.Capture(1.0, 2.0, rng));
    cv::imwrite(Path("right.png"), right.Capture(1.0, 2.0, rng));

    SyntheticImage palm(palm_, rng);
    SyntheticProp rim;
    rim.shape = SyntheticProp::Shape::kDisc;
    rim.p_CO = p_PO_;
    palm.DrawProp(rim);
    cv::imwrite(Path("palm.png"), palm.Capture(1.0, 2.0, rng));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
  StereoCameraModel stereo_;
  CameraModel palm_;
  const cv::Vec3d p_LO_{0.08, -0.03, 0.95};
  const cv::Vec3d p_PO_{0.01, 0.02, 0.22};
};

TEST_F(LocateCommandTest, StereoPairGivesTheInProcessEstimate) {
  std::string out, err;
  ASSERT_EQ(
      RunCli({"locate", "--left", Path("left.png"), "--right", Path("right.png"), "--calib",
              Path("stereo.yml"), "--object", "red_cup", "--objects", kObjects, "--time", "1.5"},
             &out, &err),
      0)
      << err;
  const auto row = ParseRow(out);
  EXPECT_EQ(row.at("detected"), "1");
  EXPECT_EQ(row.at("object"), "red_cup");
  EXPECT_EQ(row.at("time_s"), "1.5");
  // sigma_z = 0.95^2 * 0.5 / (554 * 0.12) = 6.8 mm; 3 sigma
  EXPECT_NEAR(std::stod(row.at("z_m")), p_LO_[2], 0.021);
  EXPECT_NEAR(std::stod(row.at("x_m")), p_LO_[0], 0.01);
  EXPECT_NEAR(std::stod(row.at("y_m")), p_LO_[1], 0.01);
  EXPECT_GT(std::stod(row.at("var_z_m2")), 0.0);

  // the same PNGs and calibration through the library give the same row
  const StereoLocalizer localizer(LoadStereoCameraModel(Path("stereo.yml")));
  VisualEstimate e = localizer.Locate(cv::imread(Path("left.png")), cv::imread(Path("right.png")),
                                      ObjectCatalogue::Load(kObjects).Find("red_cup").colour, 1.5);
  e.object = "red_cup";
  e.camera = "stereo";
  EXPECT_EQ(out, CsvRow(VisualEstimateCsvHeader()) + CsvRow(VisualEstimateCsvFields(e)));
}

TEST_F(LocateCommandTest, OpenCvsStereoCalibOutputIsUsedUnchanged) {
  // the pair calibrated by cv::stereoCalibrate and written as OpenCV's stereo_calib sample
  // writes it (intrinsics.yml, extrinsics.yml, 8 terms, no image size), kept in the build
  // folder for the README's example
  const testing::OpenCvStereoCalibration c =
      testing::CalibrateWithOpenCv(stereo_, cv::CALIB_RATIONAL_MODEL);
  const std::filesystem::path kept = std::filesystem::absolute("opencv_stereo_calib");
  testing::WriteStereoCalibSampleFiles(c, kept);
  std::filesystem::copy_file(Path("left.png"), kept / "left.png",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(Path("right.png"), kept / "right.png",
                             std::filesystem::copy_options::overwrite_existing);
  std::string out, err, truth;
  ASSERT_EQ(RunCli({"locate", "--left", (kept / "left.png").string(), "--right",
                    (kept / "right.png").string(), "--calib", (kept / "intrinsics.yml").string(),
                    "--calib", (kept / "extrinsics.yml").string(), "--object", "red_cup",
                    "--objects", kObjects},
                   &out, &err),
            0)
      << err;
  EXPECT_EQ(err, "") << "nothing to warn about";
  ASSERT_EQ(RunCli({"locate", "--left", Path("left.png"), "--right", Path("right.png"), "--calib",
                    Path("stereo.yml"), "--object", "red_cup", "--objects", kObjects},
                   &truth),
            0);
  const auto row = ParseRow(out), expected = ParseRow(truth);
  EXPECT_EQ(row.at("detected"), "1");
  // the calibration recovers the pair to well below a pixel: the same place within 2 mm
  for (const char* axis : {"x_m", "y_m", "z_m"}) {
    EXPECT_NEAR(std::stod(row.at(axis)), std::stod(expected.at(axis)), 0.002) << axis;
  }
}

TEST_F(LocateCommandTest, ExplicitColourRangeAndOutputFile) {
  std::string err;
  ASSERT_EQ(RunCli({"locate", "--left", Path("left.png"), "--right", Path("right.png"), "--calib",
                    Path("stereo.yml"), "--hsv", "345,15,0.4,1,0.05,1", "--out", Path("est.csv")},
                   nullptr, &err),
            0)
      << err;
  std::ifstream in(Path("est.csv"));
  const std::string csv((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto row = ParseRow(csv);
  EXPECT_EQ(row.at("detected"), "1");
  EXPECT_NEAR(std::stod(row.at("z_m")), p_LO_[2], 0.021);
}

TEST_F(LocateCommandTest, SingleImageWithKnownSize) {
  std::string out, err;
  ASSERT_EQ(RunCli({"locate", "--image", Path("palm.png"), "--calib", Path("palm.yml"), "--object",
                    "red_cup", "--objects", kObjects, "--camera", "palm"},
                   &out, &err),
            0)
      << err;
  const auto row = ParseRow(out);
  EXPECT_EQ(row.at("detected"), "1");
  EXPECT_EQ(row.at("camera"), "palm");
  EXPECT_NEAR(std::stod(row.at("range_m")), cv::norm(p_PO_), 0.05 * cv::norm(p_PO_));
  // --size-m overrides the table: twice the size, twice the range
  ASSERT_EQ(RunCli({"locate", "--image", Path("palm.png"), "--calib", Path("palm.yml"), "--object",
                    "red_cup", "--objects", kObjects, "--size-m", "0.16"},
                   &out, &err),
            0)
      << err;
  EXPECT_NEAR(std::stod(ParseRow(out).at("z_m")), 2.0 * p_PO_[2], 0.1 * p_PO_[2]);
  // without --camera the row names the image, not a camera of the simulated robot
  std::filesystem::copy_file(Path("palm.png"), Path("shot.png"));
  ASSERT_EQ(RunCli({"locate", "--image", Path("shot.png"), "--calib", Path("palm.yml"), "--object",
                    "red_cup", "--objects", kObjects},
                   &out, &err),
            0)
      << err;
  EXPECT_EQ(ParseRow(out).at("camera"), "shot");
}

TEST_F(LocateCommandTest, NoObjectInViewIsARowWithDetectedZero) {
  std::string out;
  ASSERT_EQ(RunCli({"locate", "--left", Path("left.png"), "--right", Path("right.png"), "--calib",
                    Path("stereo.yml"), "--object", "blue_bowl", "--objects", kObjects},
                   &out),
            0);
  EXPECT_EQ(ParseRow(out).at("detected"), "0");
}

// Runs the command and expects exit code 2 with every `needle` in the error text.
void ExpectInputError(const std::vector<std::string>& args,
                      const std::vector<std::string>& needles) {
  std::string out, err;
  EXPECT_EQ(RunCli(args, &out, &err), 2) << err;
  for (const std::string& needle : needles) {
    EXPECT_NE(err.find(needle), std::string::npos) << "'" << needle << "' not in: " << err;
  }
}

TEST_F(LocateCommandTest, MissingImagesAreExitCode2WithTheFile) {
  ExpectInputError({"locate", "--left", Path("absent.png"), "--right", Path("right.png"), "--calib",
                    Path("stereo.yml"), "--object", "red_cup", "--objects", kObjects},
                   {Path("absent.png"), "--left", "not found"});
  std::ofstream(Path("junk.png")) << "not a png";
  ExpectInputError({"locate", "--image", Path("junk.png"), "--calib", Path("palm.yml"), "--object",
                    "red_cup", "--objects", kObjects},
                   {Path("junk.png"), "--image"});
}

TEST_F(LocateCommandTest, ImagesOfTheWrongSizeAreExitCode2) {
  // the palm's 320x240 image against the 640x480 stereo calibration
  ExpectInputError({"locate", "--left", Path("left.png"), "--right", Path("palm.png"), "--calib",
                    Path("stereo.yml"), "--object", "red_cup", "--objects", kObjects},
                   {Path("palm.png"), "--right", "320x240", "640x480"});
  ExpectInputError({"locate", "--image", Path("left.png"), "--calib", Path("palm.yml"), "--object",
                    "red_cup", "--objects", kObjects},
                   {Path("left.png"), "640x480", "320x240"});
}

TEST_F(LocateCommandTest, MalformedCalibrationsAreExitCode2WithFileAndKey) {
  std::string text = CameraModelToYaml(palm_);
  std::ofstream(Path("no_dist.yml")) << text.substr(0, text.find("distortion_coefficients"));
  ExpectInputError({"locate", "--image", Path("palm.png"), "--calib", Path("no_dist.yml"),
                    "--object", "red_cup", "--objects", kObjects},
                   {Path("no_dist.yml"), "distortion_coefficients", "missing"});
  CameraModel bad = palm_;
  bad.K(0, 0) = -170.0;
  std::ofstream(Path("negative_f.yml")) << CameraModelToYaml(bad);
  ExpectInputError({"locate", "--image", Path("palm.png"), "--calib", Path("negative_f.yml"),
                    "--object", "red_cup", "--objects", kObjects},
                   {Path("negative_f.yml") + ":5: camera_matrix", "focal"});
  // a single-camera file given for a pair
  ExpectInputError({"locate", "--left", Path("left.png"), "--right", Path("right.png"), "--calib",
                    Path("palm.yml"), "--object", "red_cup", "--objects", kObjects},
                   {Path("palm.yml"), "camera_matrix_left"});
  ExpectInputError({"locate", "--image", Path("palm.png"), "--calib", Path("absent.yml"),
                    "--object", "red_cup", "--objects", kObjects},
                   {Path("absent.yml")});
}

TEST_F(LocateCommandTest, BadArgumentsAreExitCode2) {
  const std::string calib = Path("stereo.yml");
  // neither mode, both modes, half a pair
  ExpectInputError({"locate", "--calib", calib, "--object", "red_cup", "--objects", kObjects},
                   {"--image"});
  ExpectInputError({"locate", "--image", Path("palm.png"), "--left", Path("left.png"), "--calib",
                    calib, "--object", "red_cup", "--objects", kObjects},
                   {"--image"});
  ExpectInputError({"locate", "--left", Path("left.png"), "--calib", calib, "--object", "red_cup",
                    "--objects", kObjects},
                   {"--right"});
  ExpectInputError({"locate", "--left", Path("left.png"), "--right", Path("right.png"), "--calib",
                    calib, "--object", "purple_teapot", "--objects", kObjects},
                   {"purple_teapot", "red_cup"});
  ExpectInputError({"locate", "--left", Path("left.png"), "--right", Path("right.png"), "--calib",
                    calib, "--hsv", "0,10,0.5"},
                   {"--hsv"});
  // a single image with a colour range but no size
  ExpectInputError({"locate", "--image", Path("palm.png"), "--calib", Path("palm.yml"), "--hsv",
                    "345,15,0.4,1,0.05,1"},
                   {"--size-m"});
  // --calib is required
  std::string err;
  EXPECT_EQ(RunCli({"locate", "--image", Path("palm.png"), "--object", "red_cup"}, nullptr, &err),
            2);
}

TEST_F(LocateCommandTest, HelpDescribesTheCommand) {
  std::string out;
  EXPECT_EQ(RunCli({"locate", "--help"}, &out), 0);
  EXPECT_NE(out.find("--calib"), std::string::npos);
  EXPECT_NE(out.find("--size-m"), std::string::npos);
}

}  // namespace
}  // namespace kitchensim::perception
