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
#include "common/yaml_node.h"

namespace kitchensim::perception {
namespace {

// Bounds far outside any real camera, inside what OpenCV's remapping and rectification can
// allocate and compute with.
constexpr int kMaxImageSidePx = 65536;
constexpr double kMaxFocalPx = 1e7;
constexpr double kMaxPrincipalPointPx = 1e6;
constexpr double kMaxDistortion = 1e3;
// a baseline given in millimetres passes, with a note (NoteMillimetres)
constexpr double kMaxBaselineM = 1e4;
constexpr int kMaxMatrixSide = 16;

// OpenCV takes every line that begins with "---" for the start of a document, and loops for ever
// on some that YAML reads as text ("---x: 1" then a second "---"), and on a directive other than
// its own (found by fuzz_calibration): a calibration file is one document, with at most one "---"
// line and nothing after its dashes, and no directive but a first line "%YAML...".
void CheckOneOpenCvDocument(const std::string& text, const std::string& file) {
  std::istringstream lines(text);
  std::string line;
  int number = 0, markers = 0;
  while (std::getline(lines, line)) {
    ++number;
    // a directive: OpenCV's own on the first line only (OpenCV loops on others)
    if (!line.empty() && line[0] == '%' && (number > 1 || line.rfind("%YAML", 0) != 0)) {
      throw InputError(file, number, "",
                       "a YAML directive: a calibration file may begin with OpenCV's %YAML:1.0 "
                       "and hold no other");
    }
    if (line.rfind("---", 0) != 0) continue;
    const std::size_t rest = line.find_first_not_of(" \t\r", 3);
    if (rest != std::string::npos && line[rest] != '#') {
      throw InputError(file, number, "",
                       "a line that begins with \"---\" must be the document start alone "
                       "(OpenCV reads it as one)");
    }
    if (++markers > 1) {
      throw InputError(file, number, "", "a second YAML document: a calibration file holds one");
    }
  }
}

// OpenCV's FileStorage parsers recurse per level too, and say where they stopped only as
// "(LINE)" inside their message: the nesting is checked first, and the line taken from there.
// YAML goes through yaml-cpp first, which names the line of a syntax error and rejects a key
// given twice; and only a map goes on to OpenCV, whose YAML reader loops for ever on some
// documents whose root is not one (a scalar "----x" running on to a "-"; found by
// fuzz_calibration). OpenCV's "%YAML:1.0" directive is not YAML 1.2's "%YAML 1.0": it is
// dropped, keeping the line numbers.
void CheckStructure(const std::string& text, bool xml, bool json, const std::string& file) {
  if (xml) {
    internal::XmlOutline::Scan(text, file);
  } else if (json) {
    CheckBracketNesting(text, file, "[{", "]}");
  } else {
    CheckOneOpenCvDocument(text, file);
    const bool directive = text.rfind("%YAML:", 0) == 0;
    const std::size_t end = directive ? text.find('\n') : 0;
    const YamlNode root =
        YamlNode::LoadString(end == std::string::npos ? "" : text.substr(end), file);
    if (!root.IsMap()) {
      throw InputError(file, root.line(), "", "not an OpenCV FileStorage map of calibration keys");
    }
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
    // OpenCV's in-memory reader measures its buffer up to a NUL byte and then reads past it
    // (std::length_error inside FileStorage, found by fuzz_calibration)
    CheckNoNulByte(text_, file_, "calibration");
    CheckStructure(text_, xml, json, file_);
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
    } catch (const std::length_error&) {
      // OpenCV's YAML reader sizes a key of zero characters (" :" at a line's start) as -3 bytes
      // and asks std::string for that much (found by fuzz_calibration)
      throw InputError(file_, 0, "",
                       "not a readable OpenCV FileStorage file: OpenCV's parser failed on it "
                       "(an empty key?)");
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
  cv::FileNode Node(const std::string& key) const { return storage_[key]; }

  // A ROS camera_info file: its matrices are plain {rows, cols, data} maps (no `dt`).
  bool IsRosCameraInfo() const {
    const cv::FileNode k = storage_["camera_matrix"];
    return k.isMap() && !k["data"].empty() && k["dt"].empty();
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
    if (node.isMap() && node["dt"].empty() && !node["data"].empty()) {
      matrix = ReadRosMatrix(key, node);
    } else {
      try {
        node >> matrix;
      } catch (const cv::Exception& e) {
        Fail(key,
             "expected an !!opencv-matrix with rows, cols, dt and data: " + OpenCvReason(e.err));
      }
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

  cv::Matx34d ReadMatx34(const std::string& key) const {
    const cv::Mat m = ReadMatrix(key);
    if (m.rows != 3 || m.cols != 4) Fail(key, "expected a 3x4 matrix, found " + SizeText(m));
    return cv::Matx34d(m);
  }

  cv::Vec3d ReadVec3(const std::string& key) const {
    const cv::Mat m = ReadMatrix(key);
    if (m.total() != 3 || (m.rows != 1 && m.cols != 1)) {
      Fail(key, "expected a 3x1 vector, found " + SizeText(m));
    }
    return {m.at<double>(0), m.at<double>(1), m.at<double>(2)};
  }

  // 4, 5, 8, 12 or 14 coefficients, as OpenCV's functions take them
  cv::Vec<double, CameraModel::kDistortionTerms> ReadDistortion(const std::string& key) const {
    const cv::Mat m = ReadMatrix(key);
    const std::size_t n = m.total();
    if ((m.rows != 1 && m.cols != 1) || (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)) {
      Fail(key,
           "expected 4, 5, 8, 12 or 14 coefficients in one row or column, found " + SizeText(m));
    }
    auto dist = cv::Vec<double, CameraModel::kDistortionTerms>::all(0.0);
    for (std::size_t i = 0; i < n; ++i) {
      dist[static_cast<int>(i)] = m.at<double>(static_cast<int>(i));
      if (std::abs(dist[static_cast<int>(i)]) > kMaxDistortion) {
        Fail(key, "expected distortion coefficients in " +
                      FormatRange(-kMaxDistortion, kMaxDistortion, "") + ", found " +
                      FormatNumber(dist[static_cast<int>(i)]));
      }
    }
    return dist;
  }

  std::optional<cv::Size> ReadImageSize() const {
    if (Has("image_width") || Has("image_height")) {
      return cv::Size(ReadPositiveInt("image_width"), ReadPositiveInt("image_height"));
    }
    if (!Has("image_size")) return std::nullopt;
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
           "expected plumb_bob or rational_polynomial (OpenCV's k1, k2, p1, p2, k3[, k4, k5, "
           "k6]), found " +
               QuoteInput(model));
    }
  }

  const std::string& file() const { return file_; }

 private:
  // camera_calibration_parsers' layout: rows, cols and a flat, row-major data list
  cv::Mat ReadRosMatrix(const std::string& key, const cv::FileNode& node) const {
    const cv::FileNode rows = node["rows"], cols = node["cols"], data = node["data"];
    if (!rows.isInt() || !cols.isInt() || !data.isSeq()) {
      Fail(key, "expected rows, cols and a data list (ROS camera_info)");
    }
    const int r = static_cast<int>(rows), c = static_cast<int>(cols);
    if (r <= 0 || c <= 0 || data.size() != static_cast<std::size_t>(r) * c) {
      Fail(key, "expected rows x cols numbers in data, found " + std::to_string(data.size()));
    }
    cv::Mat m(r, c, CV_64F);
    for (int i = 0; i < r * c; ++i) {
      if (!data[i].isReal() && !data[i].isInt()) Fail(key, "expected numbers in data");
      m.at<double>(i / c, i % c) = static_cast<double>(data[i]);
    }
    return m;
  }

  std::string file_;
  std::string text_;
  cv::FileStorage storage_;
};

// The keys of one calibration, looked up in each of its files in turn.
class CalibrationSet {
 public:
  explicit CalibrationSet(const std::vector<std::filesystem::path>& files) {
    if (files.empty()) throw InputError("<command line>", 0, "--calib", "no calibration file");
    for (const auto& f : files) readers_.emplace_back(f);
  }

  const std::vector<CalibrationReader>& readers() const { return readers_; }

  // The reader with the key, or the first one (for a message about a missing key).
  const CalibrationReader& With(const std::string& key) const {
    for (const CalibrationReader& r : readers_) {
      if (r.Has(key)) return r;
    }
    return readers_.front();
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    With(key).Fail(key, message);
  }

  // The first of `keys` present in any file, or a failure naming the first (our layout's) key.
  std::string FirstPresent(std::initializer_list<const char*> keys) const {
    for (const char* key : keys) {
      for (const CalibrationReader& r : readers_) {
        if (r.Has(key)) return key;
      }
    }
    std::string alternatives;
    for (const char* key : keys) {
      alternatives += std::string(alternatives.empty() ? "" : ", ") + key;
    }
    Fail(*keys.begin(), "missing key (expected one of: " + alternatives + ")");
  }

  void CheckDistortionModels() const {
    for (const CalibrationReader& r : readers_) r.CheckDistortionModel();
  }

  // The size in the files, else the images'.
  cv::Size ImageSize(const CalibrationOptions& options) const {
    for (const CalibrationReader& r : readers_) {
      if (const auto size = r.ReadImageSize()) return *size;
    }
    if (options.image_size) return *options.image_size;
    Fail("image_width",
         "missing key (expected image_width and image_height, or image_size; with images, "
         "their size is taken)");
  }

  CameraModel ReadCamera(const std::string& matrix_key, const std::string& dist_key,
                         cv::Size size) const {
    CameraModel model;
    model.K = With(matrix_key).ReadMatx33(matrix_key);
    model.dist = With(dist_key).ReadDistortion(dist_key);
    model.width_px = size.width;
    model.height_px = size.height;
    With(matrix_key).CheckIntrinsics(model, matrix_key);
    return model;
  }

 private:
  std::vector<CalibrationReader> readers_;
};

void CheckRotation(const CalibrationReader& reader, const std::string& key, const cv::Matx33d& R) {
  const double orthogonality = cv::norm(R * R.t() - cv::Matx33d::eye());
  if (orthogonality > 1e-3 || cv::determinant(R) < 0.0) {
    reader.Fail(key, "expected a rotation matrix (orthonormal, determinant +1)");
  }
}

// A stereo baseline: not zero, and not so long that triangulation means nothing.
void CheckBaseline(const CalibrationReader& reader, const std::string& key, const cv::Vec3d& T,
                   const std::string& expected) {
  const double b = cv::norm(T);
  if (!(b > 1e-6) || b > kMaxBaselineM) {
    reader.Fail(key, "expected " + expected + " in (0, " + FormatNumber(kMaxBaselineM) +
                         "] m, found " + FormatNumber(b) + " m");
  }
}

std::string VectorText(const cv::Vec3d& v) {
  std::ostringstream out;
  out << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return out.str();
}

// Camera 1 and camera 2 with p_2 = R p_1 + T, ordered into a left-right pair.
StereoCameraModel OrderPair(const CameraModel& camera1, const CameraModel& camera2,
                            const cv::Matx33d& R, cv::Vec3d T, StereoPairOrder order,
                            std::vector<std::string>& notes) {
  // camera 2's origin in camera 1's frame (x right): where the geometry puts it
  const bool second_is_right = (-(R.t() * T))[0] > 0.0;
  bool first_is_left = true;
  switch (order) {
    case StereoPairOrder::kDetect:
      first_is_left = second_is_right;
      if (!first_is_left) {
        notes.push_back("camera 2 lies left of camera 1 (T = " + VectorText(T) +
                        "): taken as the left camera, camera 1 as the right one (state the "
                        "order to read T the other way)");
      }
      break;
    case StereoPairOrder::kFirstIsLeft:
    case StereoPairOrder::kFirstIsRight:
      first_is_left = order == StereoPairOrder::kFirstIsLeft;
      if (second_is_right != first_is_left) {
        // T names camera 2's origin in camera 1's frame: OpenCV's T is -R times it
        T = -(R * T);
        notes.push_back(
            "T points the other way for the stated order: read as camera 2's "
            "origin in camera 1's frame (OpenCV's T is -R times it)");
      }
      break;
  }
  StereoCameraModel model;
  if (first_is_left) {
    model.left = camera1;
    model.right = camera2;
    model.R = R;
    model.T = T;
  } else {
    // p_1 = R^T p_2 - R^T T: camera 2 is the left camera L, camera 1 the right one
    model.left = camera2;
    model.right = camera1;
    model.R = R.t();
    model.T = -(R.t() * T);
  }
  return model;
}

// A baseline beyond 5 m is no stereo head: most likely a calibration with the board's squares
// given in millimetres.
void NoteMillimetres(const StereoCameraModel& model, std::vector<std::string>& notes) {
  if (model.Baseline() > 5.0) {
    std::ostringstream out;
    out << "the baseline |T| = " << model.Baseline()
        << " looks like millimetres (the calibration board's squares given in mm?); kitchensim "
           "reads metres, so distances would come out "
        << "1000 times too large";
    notes.push_back(out.str());
  }
}

// Two ROS camera_info files: each camera's rectification R_i (p_rect_i = R_i p_i) and
// projection P_i, whose fourth column is (-fx' * t_x, -fy' * t_y, 0) for the offset t of its
// rectified frame from the reference camera's.
StereoCameraModel LoadRosPair(const CalibrationSet& set, const CalibrationOptions& options,
                              std::vector<std::string>& notes) {
  struct RosCamera {
    CameraModel model;
    cv::Matx33d R_rect;
    cv::Vec3d t_rect;
  };
  std::vector<RosCamera> cameras;
  for (const CalibrationReader& r : set.readers()) {
    RosCamera c;
    const cv::Size size = r.ReadImageSize().value_or(options.image_size.value_or(cv::Size(0, 0)));
    if (size.width <= 0) r.Fail("image_width", "missing key (expected image_width)");
    c.model.K = r.ReadMatx33("camera_matrix");
    c.model.dist = r.ReadDistortion("distortion_coefficients");
    c.model.width_px = size.width;
    c.model.height_px = size.height;
    r.CheckIntrinsics(c.model, "camera_matrix");
    c.R_rect = r.ReadMatx33("rectification_matrix");
    CheckRotation(r, "rectification_matrix", c.R_rect);
    const cv::Matx34d P = r.ReadMatx34("projection_matrix");
    if (!(P(0, 0) > 0.0) || !(P(1, 1) > 0.0)) {
      r.Fail("projection_matrix", "expected positive focal lengths fx', fy'");
    }
    c.t_rect = {-P(0, 3) / P(0, 0), -P(1, 3) / P(1, 1), 0.0};
    cameras.push_back(c);
  }
  // camera 2 relative to camera 1: p_2 = R2^T (R1 p_1 - (t2 - t1))
  const RosCamera& a = cameras[0];
  const RosCamera& b = cameras[1];
  const cv::Matx33d R = b.R_rect.t() * a.R_rect;
  const cv::Vec3d T = -(b.R_rect.t() * (b.t_rect - a.t_rect));
  CheckBaseline(set.readers()[1], "projection_matrix", T,
                "the right camera's Tx = -fx' * baseline with a baseline");
  return OrderPair(a.model, b.model, R, T, options.order, notes);
}

std::string WriteYaml(const std::vector<std::pair<std::string, cv::Mat>>& matrices, cv::Size size) {
  cv::FileStorage fs("calibration.yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                            cv::FileStorage::FORMAT_YAML);
  fs << "image_width" << size.width << "image_height" << size.height;
  for (const auto& [key, matrix] : matrices) fs << key << matrix;
  return fs.releaseAndGetString();
}

}  // namespace

CameraModel LoadCameraModel(const std::filesystem::path& path, const CalibrationOptions& options) {
  const CalibrationSet set({path});
  set.CheckDistortionModels();
  const std::string matrix_key = set.FirstPresent({"camera_matrix", "cameraMatrix", "K"});
  const std::string dist_key =
      set.FirstPresent({"distortion_coefficients", "dist_coeffs", "distCoeffs", "D"});
  return set.ReadCamera(matrix_key, dist_key, set.ImageSize(options));
}

StereoCameraModel LoadStereoCameraModel(const std::vector<std::filesystem::path>& files,
                                        const CalibrationOptions& options,
                                        std::vector<std::string>* notes) {
  const CalibrationSet set(files);
  set.CheckDistortionModels();
  std::vector<std::string> said;
  StereoCameraModel model;
  const bool ros_pair = set.readers().size() == 2 && set.readers()[0].IsRosCameraInfo() &&
                        set.readers()[1].IsRosCameraInfo();
  if (ros_pair) {
    model = LoadRosPair(set, options, said);
  } else {
    const cv::Size size = set.ImageSize(options);
    // keys looked up one after another, so the first missing one in file order is reported
    const std::string matrix1 =
        set.FirstPresent({"camera_matrix_left", "M1", "K1", "cameraMatrix1", "camera_matrix_1"});
    const std::string dist1 = set.FirstPresent(
        {"distortion_coefficients_left", "D1", "distCoeffs1", "distortion_coefficients_1"});
    const std::string matrix2 =
        set.FirstPresent({"camera_matrix_right", "M2", "K2", "cameraMatrix2", "camera_matrix_2"});
    const std::string dist2 = set.FirstPresent(
        {"distortion_coefficients_right", "D2", "distCoeffs2", "distortion_coefficients_2"});
    const CameraModel camera1 = set.ReadCamera(matrix1, dist1, size);
    const CameraModel camera2 = set.ReadCamera(matrix2, dist2, size);
    const cv::Matx33d R = set.With("R").ReadMatx33("R");
    CheckRotation(set.With("R"), "R", R);
    const cv::Vec3d T = set.With("T").ReadVec3("T");
    CheckBaseline(set.With("T"), "T", T, "a baseline");
    model = OrderPair(camera1, camera2, R, T, options.order, said);
  }
  NoteMillimetres(model, said);
  if (notes) notes->insert(notes->end(), said.begin(), said.end());
  return model;
}

StereoCameraModel LoadStereoCameraModel(const std::filesystem::path& path,
                                        const CalibrationOptions& options,
                                        std::vector<std::string>* notes) {
  return LoadStereoCameraModel(std::vector<std::filesystem::path>{path}, options, notes);
}

std::string CameraModelToYaml(const CameraModel& model) {
  return WriteYaml({{"camera_matrix", cv::Mat(model.K)},
                    {"distortion_coefficients", model.DistortionCoefficients()}},
                   model.size());
}

std::string StereoCameraModelToYaml(const StereoCameraModel& model) {
  return WriteYaml({{"camera_matrix_left", cv::Mat(model.left.K)},
                    {"distortion_coefficients_left", model.left.DistortionCoefficients()},
                    {"camera_matrix_right", cv::Mat(model.right.K)},
                    {"distortion_coefficients_right", model.right.DistortionCoefficients()},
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
