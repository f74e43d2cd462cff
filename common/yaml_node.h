#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kitchensim {

/// A yaml-cpp node that remembers the file it came from and its key path, so that every
/// conversion failure becomes an InputError naming file, line and key. All user-facing YAML in
/// kitchensim is read through this class; unknown keys are rejected with ExpectKeys().
class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string key_path);

  /// Parses a file. @throws InputError when it cannot be read, is larger than
  /// limits::kMaxTextBytes, nests deeper than limits::kMaxNesting, is not valid YAML, or a map
  /// has a key twice (yaml-cpp would silently answer with the first).
  static YamlNode LoadFile(const std::filesystem::path& path);
  /// Parses text; `name` stands in for the file name in messages. @throws InputError as
  /// LoadFile().
  static YamlNode LoadString(const std::string& text, const std::string& name);

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  bool IsNull() const { return !node_ || node_.IsNull(); }

  /// The child under `key`. @throws InputError when this is not a map or the key is missing.
  YamlNode Get(const std::string& key) const;
  /// The child under `key`, or nothing when absent. @throws InputError when this is not a map.
  std::optional<YamlNode> Find(const std::string& key) const;
  bool Has(const std::string& key) const;
  /// @throws InputError naming the first key of this map that is not in `allowed`.
  void ExpectKeys(std::initializer_list<const char*> allowed) const;
  void ExpectKeys(const std::vector<std::string>& allowed) const;
  /// Keys of a map, in file order.
  std::vector<std::string> Keys() const;

  /// Elements of a sequence. @throws InputError when this is not a sequence.
  std::vector<YamlNode> Elements() const;
  std::size_t size() const { return node_.size(); }

  std::string AsString() const;
  double AsDouble() const;  ///< finite numbers only; NaN and infinities are rejected
  std::int64_t AsInt() const;
  /// A whole number in [0, 2^64 - 1], e.g. a seed: no sign, no wrap-around.
  std::uint64_t AsUint64() const;
  /// An integer in [lo, hi]; `unit` (may be empty) goes into the message.
  std::int64_t AsIntIn(std::int64_t lo, std::int64_t hi, std::string_view unit = {}) const;
  bool AsBool() const;
  /// A sequence of exactly `n` finite numbers (n = 0 accepts any length).
  std::vector<double> AsDoubles(std::size_t n = 0) const;
  Eigen::Vector3d AsVector3() const;

  /// Convenience accessors for optional keys with a default.
  double GetDouble(const std::string& key, double fallback) const;
  std::int64_t GetInt(const std::string& key, std::int64_t fallback) const;
  bool GetBool(const std::string& key, bool fallback) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;

  /// A number that must lie in [lo, hi]. @throws InputError otherwise, naming the range and the
  /// unit that the key's suffix says (`rate_hz`: Hz; see UnitOfKey()).
  double AsDoubleIn(double lo, double hi) const;
  /// The same with the unit given (for keys without a unit suffix, such as `mass`).
  double AsDoubleIn(double lo, double hi, std::string_view unit) const;

  /// @throws InputError at this node with `message`.
  [[noreturn]] void Fail(const std::string& message) const;

  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  /// 1-based line of this node in its file (0 when unknown).
  int line() const;
  /// The file's folder, for resolving relative paths written in it.
  std::filesystem::path directory() const;
  /// `relative` resolved against this file's folder (absolute paths are returned unchanged).
  std::filesystem::path ResolvePath(const std::string& relative) const;
  const YAML::Node& raw() const { return node_; }

 private:
  std::string ChildPath(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string key_path_;
};

/// The unit a key's suffix names, by the project's naming rule (`rate_hz` Hz, `time_s` s,
/// `size_m` m, `speed_mps` m/s, `fov_deg` deg, ...); empty when the key names none.
std::string_view UnitOfKey(std::string_view key_path);

}  // namespace kitchensim
