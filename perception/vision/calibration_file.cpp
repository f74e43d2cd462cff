#include "perception/vision/calibration_file.h"

#include <cmath>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <vector>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/message_text.h"
#include "common/xml_outline.h"

namespace kitchensim::perception {
namespace {

// Bounds far outside any real camera, inside what OpenCV's remapping and rectification can
// allocate and compute with.
constexpr int kMaxImageSidePx = 65536;
constexpr double kMaxFocalPx = 1e7;
constexpr double kMaxPrincipalPointPx = 1e6;
constexpr double kMaxDistortion = 1e3;
constexpr double kMaxBaselineM = 100.0;
constexpr int kMaxMatrixSide = 16;

// OpenCV's FileStorage parsers recurse per level too, and say where they stopped only as
// "(LINE)" inside their message: the nesting is checked first, and the line taken from there.
void CheckNesting(const std::string& text, bool xml, bool json, const std::string& file) {
  if (xml) {
    internal::XmlOutline::Scan(text, file);
  } else if (json) {
    CheckBracketNesting(text, file, "[{", "]}");
  } else {
    CheckYamlNesting(text, file);
  }
}

int LineInOpenCvMessage(const std::string& message, int lines_prepended) {
  const std::size_t open = message.find('(');
  const std::size_t close = open == std::string::npos ? open : message.find(')', open);
  if (close == std::string::npos || close == open + 1) return 0;
  int line = 0;
  for (std::size_t i = open + 1; i < close; ++i) {
    if (message[i] < '0' || message[i] > '9' || line > 100'000'000) return 0;
    line = line * 10 + (message[i] - '0');
  }
  return std::max(0, line - lines_prepended);
}

// A FileStorage opened from a file's text, which remembers the text so that errors can name
// the line of a key (FileStorage itself reports no line numbers for YAML).
class CalibrationReader {
 public:
  explicit CalibrationReader(const std::filesystem::path& path) : file_(path.string()) {
    text_ = ReadInputFile(path, limits::kMaxTextBytes, "calibration");
    std::string to_parse = text_;
    const std::size_t first = to_parse.find_first_not_of(" \t\r\n");
    const bool xml = first != std::string::npos && to_parse[first] == '<';
    const bool json = first != std::string::npos && to_parse[first] == '{';
    CheckNesting(text_, xml, json, file_);
    // OpenCV's in-memory reader insists on the directive that its writer always emits
    int prepended = 0;
    if (!xml && !json && to_parse.rfind("%YAML", 0) != 0) {
      to_parse = "%YAML:1.0\n" + to_parse;
      prepended = 1;
    }
    try {
      storage_.open(to_parse, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    } catch (const cv::Exception& e) {
      // OpenCV's parsers pass "(LINE): what" where its error() expects the function name
      const std::string& where = e.func.find("): ") != std::string::npos ? e.func : e.err;
      throw InputError(file_, LineInOpenCvMessage(where, prepended), "",
                       "not a readable OpenCV FileStorage file: " + OpenCvReason(where));
    }
    if (!storage_.isOpened() || !storage_.root().isMap()) {
      throw InputError(file_, 0, "", "not an OpenCV FileStorage map of calibration keys");
    }
  }

  // The 1-based line where `key:` first starts a line (0 when absent).
  int LineOf(const std::string& key) const {
    std::istringstream lines(text_);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
      ++number;
      const std::size_t start = line.find_first_not_of(" \t\"<");
      if (start == std::string::npos) continue;
      if (line.compare(start, key.size(), key) != 0) continue;
      const std::size_t after = start + key.size();
      if (after < line.size() &&
          (line[after] == ':' || line[after] == '"' || line[after] == '>' || line[after] == ' ')) {
        return number;
      }
    }
    return 0;
  }

  // OpenCV's message after its "(LINE): " prefix, made printable.
  static std::string OpenCvReason(const std::string& err) {
    const std::size_t colon = err.find("): ");
    return EscapeInput(colon == std::string::npos ? err : err.substr(colon + 3), 200);
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    throw InputError(file_, key.empty() ? 0 : LineOf(key), key, message);
  }

  bool Has(const std::string& key) const { return !storage_[key].empty(); }

  // The first of `keys` present in the file, or a failure naming the first (our layout's) key.
  std::string FirstPresent(std::initializer_list<const char*> keys) const {
    for (const char* key : keys) {
      if (Has(key)) return key;
    }
    std::string alternatives;
    for (const char* key : keys)
      alternatives += std::string(alternatives.empty() ? "" : ", ") + key;
    Fail(*keys.begin(), "missing key (expected one of: " + alternatives + ")");
  }

  int ReadPositiveInt(const std::string& key) const {
    const cv::FileNode node = storage_[key];
    if (node.empty()) Fail(key, "missing key (expected a positive integer)");
    if (!node.isInt()) Fail(key, "expected a positive integer");
    const int value = static_cast<int>(node);
    if (value <= 0 || value > kMaxImageSidePx) {
      Fail(key, "expected an image size in [1, " + std::to_string(kMaxImageSidePx) +
                    "] px, found " + std::to_string(value));
    }
    return value;
  }

  cv::Mat ReadMatrix(const std::string& key) const {
    const cv::FileNode node = storage_[key];
    if (node.empty()) Fail(key, "missing key (expected an !!opencv-matrix)");
    CheckMatrixShape(node, key);
    cv::Mat matrix;
    try {
      node >> matrix;
    } catch (const cv::Exception& e) {
      Fail(key, "expected an !!opencv-matrix with rows, cols, dt and data: " + OpenCvReason(e.err));
    }
    if (matrix.empty()) Fail(key, "expected an !!opencv-matrix with rows, cols, dt and data");
    if (matrix.channels() != 1) Fail(key, "expected a single-channel matrix");
    cv::Mat as_double;
    matrix.convertTo(as_double, CV_64F);
    for (int i = 0; i < as_double.rows; ++i) {
      for (int j = 0; j < as_double.cols; ++j) {
        if (!std::isfinite(as_double.at<double>(i, j))) Fail(key, "expected finite numbers");
      }
    }
    return as_double;
  }

  // OpenCV allocates rows x cols before it reads the data: "cols: 1e9" (or a fuzzer's "T:5",
  // read as a huge number) asked for gigabytes. Calibration matrices are at most 3x3 or 1x14.
  void CheckMatrixShape(const cv::FileNode& node, const std::string& key) const {
    if (!node.isMap()) Fail(key, "expected an !!opencv-matrix with rows, cols, dt and data");
    const cv::FileNode rows = node["rows"], cols = node["cols"], data = node["data"];
    if (!rows.isInt() || !cols.isInt() || !data.isSeq()) {
      Fail(key, "expected an !!opencv-matrix with whole numbers rows and cols and a list data");
    }
    const int r = static_cast<int>(rows), c = static_cast<int>(cols);
    if (r < 1 || r > kMaxMatrixSide || c < 1 || c > kMaxMatrixSide) {
      Fail(key, "expected rows and cols in [1, " + std::to_string(kMaxMatrixSide) + "], found " +
                    std::to_string(r) + " x " + std::to_string(c));
    }
    if (data.size() != static_cast<std::size_t>(r) * static_cast<std::size_t>(c)) {
      Fail(key, "expected rows x cols = " + std::to_string(r * c) + " numbers in data, found " +
                    std::to_string(data.size()));
    }
  }

  static std::string SizeText(const cv::Mat& m) {
    return std::to_string(m.rows) + "x" + std::to_string(m.cols);
  }

  cv::Matx33d ReadMatx33(const std::string& key) const {
    const cv::Mat m = ReadMatrix(key);
    if (m.rows != 3 || m.cols != 3) Fail(key, "expected a 3x3 matrix, found " + SizeText(m));
    return cv::Matx33d(m);
  }

  cv::Vec3d ReadVec3(const std::string& key) const {
    const cv::Mat m = ReadMatrix(key);
    if (m.total() != 3 || (m.rows != 1 && m.cols != 1)) {
      Fail(key, "expected a 3x1 vector, found " + SizeText(m));
    }
    return {m.at<double>(0), m.at<double>(1), m.at<double>(2)};
  }

  cv::Vec<double, 5> ReadDistortion(const std::string& key) const {
    const cv::Mat m = ReadMatrix(key);
    const std::size_t n = m.total();
    if ((m.rows != 1 && m.cols != 1) || (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)) {
      Fail(key,
           "expected 4, 5, 8, 12 or 14 coefficients in one row or column, found " + SizeText(m));
    }
    cv::Vec<double, 5> dist{0, 0, 0, 0, 0};
    for (std::size_t i = 0; i < std::min<std::size_t>(n, 5); ++i) {
      dist[static_cast<int>(i)] = m.at<double>(static_cast<int>(i));
      if (std::abs(dist[static_cast<int>(i)]) > kMaxDistortion) {
        Fail(key, "expected distortion coefficients in " +
                      FormatRange(-kMaxDistortion, kMaxDistortion, "") + ", found " +
                      FormatNumber(dist[static_cast<int>(i)]));
      }
    }
    for (std::size_t i = 5; i < n; ++i) {
      if (m.at<double>(static_cast<int>(i)) != 0.0) {
        Fail(key, "only the 5-term model (k1, k2, p1, p2, k3) is supported; coefficient " +
                      std::to_string(i + 1) + " is not zero");
      }
    }
    return dist;
  }

  cv::Size ReadImageSize() const {
    if (Has("image_width") || Has("image_height") || !Has("image_size")) {
      return {ReadPositiveInt("image_width"), ReadPositiveInt("image_height")};
    }
    const cv::FileNode node = storage_["image_size"];
    if (!node.isSeq() || node.size() != 2 || !node[0].isInt() || !node[1].isInt()) {
      Fail("image_size", "expected [width, height] in pixels");
    }
    const cv::Size size(static_cast<int>(node[0]), static_cast<int>(node[1]));
    if (size.width <= 0 || size.height <= 0 || size.width > kMaxImageSidePx ||
        size.height > kMaxImageSidePx) {
      Fail("image_size", "expected [width, height] in [1, " + std::to_string(kMaxImageSidePx) +
                             "] px, found [" + std::to_string(size.width) + ", " +
                             std::to_string(size.height) + "]");
    }
    return size;
  }

  CameraModel ReadCamera(const std::string& matrix_key, const std::string& dist_key,
                         cv::Size size) const {
    CameraModel model;
    model.K = ReadMatx33(matrix_key);
    model.dist = ReadDistortion(dist_key);
    model.width_px = size.width;
    model.height_px = size.height;
    CheckIntrinsics(model, matrix_key);
    return model;
  }

  void CheckIntrinsics(const CameraModel& model, const std::string& key) const {
    const cv::Matx33d& K = model.K;
    if (!(K(0, 0) > 0.0) || !(K(1, 1) > 0.0) || K(0, 0) > kMaxFocalPx || K(1, 1) > kMaxFocalPx) {
      Fail(key, "expected focal lengths fx, fy in (0, " + FormatNumber(kMaxFocalPx) +
                    "] px, found " + FormatNumber(K(0, 0)) + ", " + FormatNumber(K(1, 1)));
    }
    if (std::abs(K(0, 1)) > kMaxFocalPx || std::abs(K(0, 2)) > kMaxPrincipalPointPx ||
        std::abs(K(1, 2)) > kMaxPrincipalPointPx) {
      Fail(key, "expected a skew within " + FormatNumber(kMaxFocalPx) +
                    " px and a principal point within " + FormatNumber(kMaxPrincipalPointPx) +
                    " px of the origin, found s " + FormatNumber(K(0, 1)) + ", cx " +
                    FormatNumber(K(0, 2)) + ", cy " + FormatNumber(K(1, 2)));
    }
    if (K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0) {
      Fail(key, "expected the intrinsics form [fx s cx; 0 fy cy; 0 0 1]");
    }
  }

  // ROS-style files name their model; a fisheye (equidistant) file has 4 coefficients that
  // would otherwise pass as k1, k2, p1, p2
  void CheckDistortionModel() const {
    const cv::FileNode node = storage_["distortion_model"];
    if (node.empty()) return;
    const std::string model = node.isString() ? static_cast<std::string>(node) : std::string();
    if (model != "plumb_bob" && model != "radtan" && model != "rational_polynomial") {
      Fail("distortion_model",
           "expected plumb_bob (OpenCV's k1, k2, p1, p2, k3), found " + QuoteInput(model));
    }
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::string text_;
  cv::FileStorage storage_;
};

std::string WriteYaml(const std::vector<std::pair<std::string, cv::Mat>>& matrices, cv::Size size) {
  cv::FileStorage fs("calibration.yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                            cv::FileStorage::FORMAT_YAML);
  fs << "image_width" << size.width << "image_height" << size.height;
  for (const auto& [key, matrix] : matrices) fs << key << matrix;
  return fs.releaseAndGetString();
}

cv::Mat DistRow(const cv::Vec<double, 5>& dist) { return cv::Mat(cv::Mat(dist).t()); }

}  // namespace

CameraModel LoadCameraModel(const std::filesystem::path& path) {
  const CalibrationReader reader(path);
  reader.CheckDistortionModel();
  const std::string matrix_key = reader.FirstPresent({"camera_matrix", "cameraMatrix", "K"});
  const std::string dist_key =
      reader.FirstPresent({"distortion_coefficients", "dist_coeffs", "distCoeffs", "D"});
  return reader.ReadCamera(matrix_key, dist_key, reader.ReadImageSize());
}

StereoCameraModel LoadStereoCameraModel(const std::filesystem::path& path) {
  const CalibrationReader reader(path);
  reader.CheckDistortionModel();
  const cv::Size size = reader.ReadImageSize();
  // keys looked up one after another, so the first missing one in file order is reported
  const std::string left_matrix =
      reader.FirstPresent({"camera_matrix_left", "M1", "K1", "cameraMatrix1", "camera_matrix_1"});
  const std::string left_dist = reader.FirstPresent(
      {"distortion_coefficients_left", "D1", "distCoeffs1", "distortion_coefficients_1"});
  const std::string right_matrix =
      reader.FirstPresent({"camera_matrix_right", "M2", "K2", "cameraMatrix2", "camera_matrix_2"});
  const std::string right_dist = reader.FirstPresent(
      {"distortion_coefficients_right", "D2", "distCoeffs2", "distortion_coefficients_2"});
  StereoCameraModel model;
  model.left = reader.ReadCamera(left_matrix, left_dist, size);
  model.right = reader.ReadCamera(right_matrix, right_dist, size);
  model.R = reader.ReadMatx33("R");
  const double orthogonality = cv::norm(model.R * model.R.t() - cv::Matx33d::eye());
  if (orthogonality > 1e-3 || cv::determinant(model.R) < 0.0) {
    reader.Fail("R", "expected a rotation matrix (orthonormal, determinant +1)");
  }
  model.T = reader.ReadVec3("T");
  if (cv::norm(model.T) <= 1e-6 || cv::norm(model.T) > kMaxBaselineM) {
    reader.Fail("T", "expected a baseline in (0, " + FormatNumber(kMaxBaselineM) + "] m, found " +
                         FormatNumber(cv::norm(model.T)) + " m");
  }
  return model;
}

std::string CameraModelToYaml(const CameraModel& model) {
  return WriteYaml(
      {{"camera_matrix", cv::Mat(model.K)}, {"distortion_coefficients", DistRow(model.dist)}},
      model.size());
}

std::string StereoCameraModelToYaml(const StereoCameraModel& model) {
  return WriteYaml({{"camera_matrix_left", cv::Mat(model.left.K)},
                    {"distortion_coefficients_left", DistRow(model.left.dist)},
                    {"camera_matrix_right", cv::Mat(model.right.K)},
                    {"distortion_coefficients_right", DistRow(model.right.dist)},
                    {"R", cv::Mat(model.R)},
                    {"T", cv::Mat(model.T)}},
                   model.left.size());
}

void SaveCameraModel(const std::filesystem::path& path, const CameraModel& model) {
  WriteFileAtomically(path, CameraModelToYaml(model));
}

void SaveStereoCameraModel(const std::filesystem::path& path, const StereoCameraModel& model) {
  WriteFileAtomically(path, StereoCameraModelToYaml(model));
}

void ValidateCameraModel(const CameraModel& model, const std::string& source) {
  if (model.width_px <= 0 || model.height_px <= 0) {
    throw InputError(source, 0, "image_width", "expected a positive image size");
  }
  if (!(model.fx() > 0.0) || !(model.fy() > 0.0)) {
    throw InputError(source, 0, "camera_matrix", "expected positive focal lengths");
  }
}

}  // namespace kitchensim::perception
