#include "perception/vision/calibration_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>

#include "common/input_error.h"
#include "tests/perception/vision/opencv_stereo_calibration.h"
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
      {"six_terms",
       Replace(kMono, "   cols: 5\n   dt: d\n   data: [ -0.28, 0.09, 0., 0., -0.012 ]",
               "   cols: 6\n   dt: d\n   data: [ -0.28, 0.09, 0., 0., -0.012, 0.1 ]"),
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

void ExpectMatEq(const cv::Mat& expected, const cv::Matx33d& actual, const std::string& what) {
  EXPECT_EQ(cv::norm(cv::Mat(actual) - expected, cv::NORM_INF), 0.0) << what;
}

// Distortion coefficients as OpenCV returned them (OpenCV 4.6 returns 14 for the rational
// model, the last six zero), against the model's.
void ExpectDistortion(const cv::Mat& expected, const CameraModel& model) {
  CameraModel as_returned;
  for (int i = 0; i < static_cast<int>(expected.total()); ++i) {
    as_returned.dist[i] = expected.at<double>(i);
  }
  EXPECT_EQ(model.DistortionTerms(), as_returned.DistortionTerms());
  for (int i = 0; i < CameraModel::kDistortionTerms; ++i) {
    const double e = i < static_cast<int>(expected.total()) ? expected.at<double>(i) : 0.0;
    EXPECT_EQ(model.dist[i], e) << "term " << i;
  }
}

TEST_F(CalibrationFileTest, OpenCvsStereoCalibOutputLoadsUnchanged) {
  // cv::stereoCalibrate's own outputs, written as its stereo_calib sample writes them: two
  // files, 8 rational distortion terms, no image size
  const testing::OpenCvStereoCalibration c =
      testing::CalibrateWithOpenCv(testing::HeadStereoModel(), cv::CALIB_RATIONAL_MODEL);
  EXPECT_LT(c.rms_px, 1e-3) << "exact corners calibrate to what they came from";
  CameraModel rational;
  rational.dist[5] = c.D1.at<double>(5);
  EXPECT_NE(rational.dist[5], 0.0) << "k4 is estimated";
  testing::WriteStereoCalibSampleFiles(c, dir_);
  const std::vector<std::filesystem::path> files = {dir_ / "intrinsics.yml",
                                                    dir_ / "extrinsics.yml"};
  // the size is not in the files: without images it is an error that says so
  try {
    LoadStereoCameraModel(files);
    ADD_FAILURE() << "no image size, no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "image_width") << e.what();
    EXPECT_NE(std::string(e.what()).find("images"), std::string::npos) << e.what();
  }
  CalibrationOptions options;
  options.image_size = cv::Size(640, 480);
  std::vector<std::string> notes;
  const StereoCameraModel m = LoadStereoCameraModel(files, options, &notes);
  EXPECT_TRUE(notes.empty()) << notes.front();
  ExpectMatEq(c.M1, m.left.K, "M1");
  ExpectMatEq(c.M2, m.right.K, "M2");
  ExpectDistortion(c.D1, m.left);
  ExpectDistortion(c.D2, m.right);
  ExpectMatEq(c.R, m.R, "R");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(m.T[i], c.T.at<double>(i));
  EXPECT_EQ(m.left.size(), cv::Size(640, 480));
  EXPECT_NEAR(m.Baseline(), testing::HeadStereoModel().Baseline(), 1e-6);
}

TEST_F(CalibrationFileTest, EveryDistortionLengthOpenCvWrites) {
  // 12 (thin prism) and 14 (tilted sensor) terms from cv::stereoCalibrate itself; the model
  // projects with them as cv::projectPoints does
  for (const int flags :
       {cv::CALIB_RATIONAL_MODEL | cv::CALIB_THIN_PRISM_MODEL,
        cv::CALIB_RATIONAL_MODEL | cv::CALIB_THIN_PRISM_MODEL | cv::CALIB_TILTED_MODEL}) {
    testing::OpenCvStereoCalibration c =
        testing::CalibrateWithOpenCv(testing::HeadStereoModel(), flags);
    // make every term non-zero, so that none can be dropped unnoticed
    for (int i = 0; i < static_cast<int>(c.D1.total()); ++i) {
      c.D1.at<double>(i) += 1e-4 * (i + 1);
    }
    testing::WriteStereoCalibSampleFiles(c, dir_);
    CalibrationOptions options;
    options.image_size = cv::Size(640, 480);
    const StereoCameraModel m =
        LoadStereoCameraModel({dir_ / "intrinsics.yml", dir_ / "extrinsics.yml"}, options);
    ExpectDistortion(c.D1, m.left);
    const std::vector<cv::Point3d> points = {{0.1, -0.05, 0.8}, {-0.2, 0.15, 0.7}};
    std::vector<cv::Point2d> expected;
    cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), c.M1, c.D1, expected);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const cv::Point2d px = m.left.Project(cv::Vec3d(points[k].x, points[k].y, points[k].z));
      EXPECT_NEAR(px.x, expected[k].x, 1e-9);
      EXPECT_NEAR(px.y, expected[k].y, 1e-9);
      // and back: the bearing of the pixel points at the point
      const cv::Vec3d b = m.left.Bearing(px);
      const cv::Vec3d u = cv::normalize(cv::Vec3d(points[k].x, points[k].y, points[k].z));
      EXPECT_LT(cv::norm(b - u), 1e-7);
    }
  }
  // 4 terms (k1, k2, p1, p2), as older tools write
  const CameraModel four = LoadCameraModel(Write(
      "four.yml", Replace(kMono, "   cols: 5\n   dt: d\n   data: [ -0.28, 0.09, 0., 0., -0.012 ]",
                          "   cols: 4\n   dt: d\n   data: [ -0.28, 0.09, 0.001, 0. ]")));
  EXPECT_EQ(four.dist[2], 0.001);
  EXPECT_EQ(four.dist[4], 0.0);
}

TEST_F(CalibrationFileTest, ThePairsOrderIsDetectedOrStated) {
  const testing::OpenCvStereoCalibration c =
      testing::CalibrateWithOpenCv(testing::HeadStereoModel(), cv::CALIB_RATIONAL_MODEL);
  CalibrationOptions options;
  options.image_size = cv::Size(640, 480);
  // the pair calibrated with the images the other way round: camera 1 is the right camera
  testing::OpenCvStereoCalibration swapped = c.Clone();
  swapped.M1 = c.M2;
  swapped.D1 = c.D2;
  swapped.M2 = c.M1;
  swapped.D2 = c.D1;
  swapped.R = c.R.t();
  swapped.T = -(c.R.t() * c.T);
  testing::WriteStereoCalibSampleFiles(swapped, dir_);
  const std::vector<std::filesystem::path> files = {dir_ / "intrinsics.yml",
                                                    dir_ / "extrinsics.yml"};
  std::vector<std::string> notes;
  const StereoCameraModel detected = LoadStereoCameraModel(files, options, &notes);
  ExpectMatEq(c.M1, detected.left.K, "the left camera found");
  EXPECT_LT(cv::norm(cv::Mat(detected.R) - c.R, cv::NORM_INF), 1e-12);
  EXPECT_LT(cv::norm(cv::Mat(detected.T) - c.T, cv::NORM_INF), 1e-12);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("camera 2 lies left of camera 1"), std::string::npos) << notes[0];
  // stated: right-left reads the same files the same way, with nothing to say
  notes.clear();
  options.order = StereoPairOrder::kFirstIsRight;
  const StereoCameraModel stated = LoadStereoCameraModel(files, options, &notes);
  ExpectMatEq(c.M1, stated.left.K, "stated order");
  EXPECT_TRUE(notes.empty());

  // T written the other way (the right camera's origin in the left frame), order stated
  testing::OpenCvStereoCalibration other_sign = c.Clone();
  other_sign.T = -(c.R.t() * c.T);
  testing::WriteStereoCalibSampleFiles(other_sign, dir_);
  notes.clear();
  options.order = StereoPairOrder::kFirstIsLeft;
  const StereoCameraModel flipped = LoadStereoCameraModel(files, options, &notes);
  EXPECT_LT(cv::norm(cv::Mat(flipped.T) - c.T, cv::NORM_INF), 1e-12);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("other way"), std::string::npos) << notes[0];
}

TEST_F(CalibrationFileTest, ABaselineInMillimetresIsNoted) {
  testing::OpenCvStereoCalibration c =
      testing::CalibrateWithOpenCv(testing::HeadStereoModel(), cv::CALIB_RATIONAL_MODEL);
  c.T *= 1000.0;  // the board's squares given as 30 (mm) instead of 0.03 (m)
  testing::WriteStereoCalibSampleFiles(c, dir_);
  CalibrationOptions options;
  options.image_size = cv::Size(640, 480);
  std::vector<std::string> notes;
  LoadStereoCameraModel({dir_ / "intrinsics.yml", dir_ / "extrinsics.yml"}, options, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("millimetres"), std::string::npos) << notes[0];
}

// A ROS camera_info file as camera_calibration_parsers writes it.
std::string RosCameraInfo(const std::string& name, const cv::Mat& K, const cv::Mat& D,
                          const cv::Mat& R, const cv::Mat& P, const std::string& model) {
  auto matrix = [](const cv::Mat& m) {
    std::ostringstream out;
    out << "\n  rows: " << m.rows << "\n  cols: " << m.cols << "\n  data: [";
    out.precision(17);
    for (int i = 0; i < static_cast<int>(m.total()); ++i) {
      out << (i ? ", " : "") << m.at<double>(i);
    }
    out << "]\n";
    return out.str();
  };
  cv::Mat D_row = D.reshape(1, 1);
  return "image_width: 640\nimage_height: 480\ncamera_name: " + name +
         "\ncamera_matrix:" + matrix(K) + "distortion_model: " + model +
         "\ndistortion_coefficients:" + matrix(D_row) + "rectification_matrix:" + matrix(R) +
         "projection_matrix:" + matrix(P);
}

TEST_F(CalibrationFileTest, RosCameraInfoPerCamera) {
  for (const int flags : {0, static_cast<int>(cv::CALIB_RATIONAL_MODEL)}) {
    const testing::OpenCvStereoCalibration c =
        testing::CalibrateWithOpenCv(testing::HeadStereoModel(), flags);
    const std::string model = flags ? "rational_polynomial" : "plumb_bob";
    const auto left = Write("left.yaml", RosCameraInfo("head_left", c.M1, c.D1, c.R1, c.P1, model));
    const auto right =
        Write("right.yaml", RosCameraInfo("head_right", c.M2, c.D2, c.R2, c.P2, model));
    const CameraModel mono = LoadCameraModel(left);
    ExpectMatEq(c.M1, mono.K, "ROS camera_matrix");
    EXPECT_EQ(mono.size(), cv::Size(640, 480));
    // R and T from the rectifications and the right projection's Tx = -fx' * baseline
    for (const auto& order : {std::vector<std::filesystem::path>{left, right},
                              std::vector<std::filesystem::path>{right, left}}) {
      std::vector<std::string> notes;
      const StereoCameraModel m = LoadStereoCameraModel(order, {}, &notes);
      ExpectMatEq(c.M1, m.left.K, "left camera");
      ExpectDistortion(c.D1, m.left);
      EXPECT_LT(cv::norm(cv::Mat(m.R) - c.R, cv::NORM_INF), 1e-9);
      EXPECT_LT(cv::norm(cv::Mat(m.T) - c.T, cv::NORM_INF), 1e-9);
      EXPECT_EQ(notes.size(), order.front() == left ? 0u : 1u) << "a swap is said";
    }
  }
}

}  // namespace
}  // namespace kitchensim::perception
