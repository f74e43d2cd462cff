#include "perception/vision/calibration_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "tests/perception/vision/synthetic_images.h"

namespace kitchensim::perception {
namespace {

class CalibrationFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("kitchensim_calib_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path dir_;
};

constexpr const char* kMono = R"(%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 170., 0., 159.5, 0., 170., 119.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.28, 0.09, 0., 0., -0.012 ]
avg_reprojection_error: 0.21
)";

// The keys and layout of OpenCV's stereo_calib sample (intrinsics.yml + extrinsics.yml), with
// the image size added and in float precision as some tools write
constexpr const char* kStereoCalibSample = R"(%YAML:1.0
image_width: 640
image_height: 480
M1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 554., 0., 321.3, 0., 553.2, 238.1, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 14
   dt: d
   data: [ -0.06, 0.03, 0.0004, -0.0003, 0., 0., 0., 0., 0., 0., 0., 0., 0., 0. ]
M2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 556.5, 0., 318.2, 0., 555.9, 241.4, 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -0.055, 0.025, -0.0002, 0.0005, 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -0.12, 0., 0. ]
R1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
)";

TEST_F(CalibrationFileTest, MonoRoundTripIsExact) {
  const CameraModel model = testing::PalmCameraModel();
  const std::filesystem::path path = dir_ / "palm.yml";
  SaveCameraModel(path, model);
  const CameraModel read = LoadCameraModel(path);
  EXPECT_EQ(read.K, model.K);
  EXPECT_EQ(read.dist, model.dist);
  EXPECT_EQ(read.width_px, 320);
  EXPECT_EQ(read.height_px, 240);
  // what we write is what OpenCV writes: the directive and the matrix tag
  const std::string text = CameraModelToYaml(model);
  EXPECT_EQ(text.rfind("%YAML:1.0", 0), 0u);
  EXPECT_NE(text.find("camera_matrix: !!opencv-matrix"), std::string::npos);
}

TEST_F(CalibrationFileTest, StereoRoundTripIsExact) {
  const StereoCameraModel model = testing::HeadStereoModel();
  const std::filesystem::path path = dir_ / "stereo.yml";
  SaveStereoCameraModel(path, model);
  const StereoCameraModel read = LoadStereoCameraModel(path);
  EXPECT_EQ(read.left.K, model.left.K);
  EXPECT_EQ(read.left.dist, model.left.dist);
  EXPECT_EQ(read.right.K, model.right.K);
  EXPECT_EQ(read.right.dist, model.right.dist);
  EXPECT_EQ(read.R, model.R);
  EXPECT_EQ(read.T, model.T);
  EXPECT_EQ(read.right.size(), cv::Size(640, 480));
}

TEST_F(CalibrationFileTest, ReadsOpenCvCalibrationSampleOutput) {
  const CameraModel model = LoadCameraModel(Write("camera.yml", kMono));
  EXPECT_DOUBLE_EQ(model.fx(), 170.0);
  EXPECT_DOUBLE_EQ(model.dist[4], -0.012);
}

TEST_F(CalibrationFileTest, ReadsStereoCalibSampleKeys) {
  const StereoCameraModel model = LoadStereoCameraModel(Write("stereo.yml", kStereoCalibSample));
  EXPECT_NEAR(model.left.cx(), 321.3, 1e-4);  // stored as float
  EXPECT_DOUBLE_EQ(model.right.fx(), 556.5);
  EXPECT_DOUBLE_EQ(model.right.dist[3], 0.0005);
  EXPECT_DOUBLE_EQ(model.Baseline(), 0.12);
}

TEST_F(CalibrationFileTest, ReadsAFileWithoutTheYamlDirective) {
  std::string text = kMono;
  text = text.substr(text.find("---") + 4);
  const CameraModel model = LoadCameraModel(Write("bare.yml", text));
  EXPECT_DOUBLE_EQ(model.cy(), 119.5);
}

// Replaces the first occurrence of `from` in `text`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST_F(CalibrationFileTest, MalformedFilesNameFileLineAndKey) {
  struct Case {
    std::string name;
    std::string text;
    std::string key;
    int line;
  };
  const std::vector<Case> cases = {
      {"missing_key", Replace(kMono, "distortion_coefficients", "distortion"),
       "distortion_coefficients", 0},
      {"wrong_size",
       Replace(kMono,
               "   cols: 3\n   dt: d\n   data: [ 170., 0., 159.5, 0., 170., 119.5, 0., 0., 1. ]",
               "   cols: 2\n   dt: d\n   data: [ 170., 0., 159.5, 0., 170., 119.5 ]"),
       "camera_matrix", 5},
      {"zero_focal", Replace(kMono, "[ 170., 0., 159.5", "[ 0., 0., 159.5"), "camera_matrix", 5},
      {"negative_focal", Replace(kMono, "0., 170., 119.5", "0., -170., 119.5"), "camera_matrix", 5},
      {"negative_width", Replace(kMono, "image_width: 320", "image_width: -320"), "image_width", 3},
      {"missing_height", Replace(kMono, "image_height: 240\n", ""), "image_height", 0},
      {"not_a_matrix",
       Replace(kMono, "distortion_coefficients: !!opencv-matrix",
               "distortion_coefficients: 3\nx: !!opencv-matrix"),
       "distortion_coefficients", 10},
      // beyond what OpenCV can rectify or allocate (issue 18)
      {"huge_width", Replace(kMono, "image_width: 320", "image_width: 2147483647"), "image_width",
       3},
      {"huge_focal", Replace(kMono, "[ 170., 0., 159.5", "[ 1e300, 0., 159.5"), "camera_matrix", 5},
      {"huge_distortion", Replace(kMono, "[ -0.28, 0.09", "[ -1e9, 0.09"),
       "distortion_coefficients", 10},
      // OpenCV allocated rows x cols before reading the data (found by fuzz_calibration)
      {"huge_cols", Replace(kMono, "   cols: 5", "   cols: 1000000000"), "distortion_coefficients",
       10},
      {"data_too_short", Replace(kMono, "[ -0.28, 0.09, 0., 0., -0.012 ]", "[ -0.28 ]"),
       "distortion_coefficients", 10},
      {"nonzero_k4",
       Replace(kMono, "   cols: 5\n   dt: d\n   data: [ -0.28, 0.09, 0., 0., -0.012 ]",
               "   cols: 8\n   dt: d\n   data: [ -0.28, 0.09, 0., 0., -0.012, 0.1, 0., 0. ]"),
       "distortion_coefficients", 10},
  };
  for (const Case& c : cases) {
    const std::filesystem::path path = Write(c.name + ".yml", c.text);
    try {
      LoadCameraModel(path);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string()) << c.name;
      EXPECT_EQ(e.key(), c.key) << c.name << ": " << e.what();
      EXPECT_EQ(e.line(), c.line) << c.name << ": " << e.what();
    }
  }
}

TEST_F(CalibrationFileTest, MalformedStereoExtrinsicsAreRejected) {
  const std::string not_rotation =
      Replace(kStereoCalibSample, "data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]",
              "data: [ 2., 0., 0., 0., 1., 0., 0., 0., 1. ]");
  EXPECT_THROW(
      {
        try {
          LoadStereoCameraModel(Write("r.yml", not_rotation));
        } catch (const InputError& e) {
          EXPECT_EQ(e.key(), "R");
          throw;
        }
      },
      InputError);
  const std::string zero_baseline =
      Replace(kStereoCalibSample, "[ -0.12, 0., 0. ]", "[ 0., 0., 0. ]");
  EXPECT_THROW(LoadStereoCameraModel(Write("t.yml", zero_baseline)), InputError);
  const std::string no_t = Replace(kStereoCalibSample, "T: !!opencv-matrix", "U: !!opencv-matrix");
  EXPECT_THROW(LoadStereoCameraModel(Write("no_t.yml", no_t)), InputError);
  // a single-camera file is not a stereo calibration
  EXPECT_THROW(LoadStereoCameraModel(Write("mono.yml", kMono)), InputError);
}

TEST_F(CalibrationFileTest, FisheyeModelIsRejected) {
  const std::string fisheye =
      Replace(kMono, "avg_reprojection_error", "distortion_model: equidistant\nx");
  try {
    LoadCameraModel(Write("fisheye.yml", fisheye));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "distortion_model");
    EXPECT_EQ(e.line(), 15);
  }
  const std::string plumb_bob =
      Replace(kMono, "avg_reprojection_error", "distortion_model: plumb_bob\nx");
  EXPECT_NO_THROW(LoadCameraModel(Write("plumb_bob.yml", plumb_bob)));
}

TEST_F(CalibrationFileTest, UnreadableFilesAreInputErrors) {
  EXPECT_THROW(LoadCameraModel(dir_ / "absent.yml"), InputError);
  EXPECT_THROW(LoadCameraModel(Write("garbage.yml", "camera_matrix: [1, 2\n  ]]]: {")), InputError);
}

TEST_F(CalibrationFileTest, OpenCvParseErrorsNameTheLineOpenCvStoppedAt) {
  // a key without its colon on line 3 of the file (line 4 of what OpenCV read: we prepend the
  // %YAML directive)
  try {
    LoadCameraModel(Write("no_colon.yml", "image_width: 320\nimage_height: 240\ncamera_matrix\n"));
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_GE(e.line(), 3) << e.what();
    EXPECT_LE(e.line(), 4) << e.what();
    EXPECT_EQ(std::string(e.what()).find("OpenCV("), std::string::npos) << e.what();
  }
  std::string deep = "image_width: 320\nx: ";
  for (int i = 0; i < 100000; ++i) deep += "[";
  try {
    LoadCameraModel(Write("deep.yml", deep));
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "nesting");
    EXPECT_EQ(e.line(), 2);
  }
}

}  // namespace
}  // namespace kitchensim::perception
