#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/yaml_node.h"

namespace kitchensim::control {

/// What a parameter of a task vocabulary entry (a controller, a condition, an effect) holds.
enum class ParameterKind {
  kNumber,    ///< a finite real number in [min, max], in `unit`
  kInteger,   ///< a whole number in [min, max]
  kFlag,      ///< true or false
  kVector3,   ///< three finite numbers, each in [min, max]
  kChoice,    ///< one of `choices`
  kResource,  ///< the id of one of the task's resources (see ResourceTable)
  kText,      ///< free text (a note)
};
const char* ToString(ParameterKind kind);

/// One typed parameter, as `kitchensim vocabulary` lists it and as a task file's key is checked
/// against it at load.
struct ParameterSpec {
  std::string name;     ///< the key in the file
  std::string section;  ///< where the key is written: "set_points", "gains", "parameters" or ""
  ParameterKind kind = ParameterKind::kNumber;
  std::string unit;  ///< SI unit ("m", "m/s", "N", "s", "1/s", "deg"), "" when dimensionless
  double min = -std::numeric_limits<double>::infinity();  ///< inclusive bounds of a number,
  double max = std::numeric_limits<double>::infinity();   ///< an integer or each component
  std::vector<std::string> choices;                       ///< kChoice
  bool required = false;
  std::string fallback;  ///< the default, as text ("" when required)
  std::string description;
};

/// The names a parameter may refer to, known when a task loads: its resources by id.
struct ParameterNames {
  std::vector<std::string> resources;  ///< resource ids; a kResource value is an index into it
};

/// Where the keys of one vocabulary entry stand in a file: one or more YAML maps, each with its
/// section name ("" for keys inline beside the entry's name), and the keys of those maps that are
/// not parameters (the entry's own name key, such as `condition` or `effect`).
struct ParameterSource {
  std::vector<std::pair<std::string, YamlNode>> sections;
  std::set<std::string> reserved;
  std::string entry;  ///< the entry's name, for messages ("controller 'cartesian_servo'")
};

/// The shortest text that reads back as `v` ("0.35"; infinite bounds print as "-inf", "inf").
std::string FormatBound(double v);
/// The index of `node`'s text in `names`. @throws InputError listing the names otherwise.
int ChoiceIndex(const YamlNode& node, const std::vector<std::string>& names);
/// The node of `spec` in `source`, if written.
std::optional<YamlNode> Find(const ParameterSource& source, const ParameterSpec& spec);
/// @throws InputError: the required parameter is missing.
[[noreturn]] void MissingKey(const ParameterSource& source, const ParameterSpec& spec);
/// @throws InputError at the first key of the source that no spec reads, listing the known keys.
void CheckKeys(const ParameterSource& source, const std::vector<ParameterSpec>& specs);
/// "max_speed_mps (gains, m/s, 0.01 to 1, default 0.15): tcp speed at E = 1".
std::string DescribeParameter(const ParameterSpec& spec);

/// A schema of typed parameters bound to the fields of a plain struct P: reads P from a
/// ParameterSource, checking every key (an unknown key, a value out of range, a missing required
/// key are InputErrors at the key's line, naming the known keys or the range and unit) and
/// filling the fields of keys not given with their defaults. A key in the file is either read
/// into a field or an error.
///
///   struct Params { double max_speed_mps = 0.15; };
///   Schema<Params> schema;
///   schema.Number("max_speed_mps", "gains", "m/s", 0.01, 1.0, "tcp speed at E = 1",
///                 &Params::max_speed_mps);
///
/// The default of a field is its value in the schema's prototype (by default P{}, the struct's
/// member initialisers), so that entries sharing a parameter struct can differ in defaults.
template <class P>
class Schema {
 public:
  Schema() = default;
  explicit Schema(P prototype) : prototype_(std::move(prototype)) {}

  Schema& Number(std::string name, std::string section, std::string unit, double min, double max,
                 std::string description, double P::*field) {
    ParameterSpec spec = Base(name, section, ParameterKind::kNumber, description, field);
    spec.unit = std::move(unit);
    spec.min = min;
    spec.max = max;
    return Add(spec, [field, min, max, unit = spec.unit](P& p, const YamlNode& node,
                                                         const ParameterNames&) {
      const double v = node.AsDouble();
      if (v < min || v > max) {
        node.Fail("expected a number from " + FormatBound(min) + " to " + FormatBound(max) +
                  (unit.empty() ? "" : " " + unit) + ", found " + FormatBound(v));
      }
      p.*field = v;
    });
  }
  Schema& Integer(std::string name, std::string section, int min, int max, std::string description,
                  int P::*field) {
    ParameterSpec spec = Base(name, section, ParameterKind::kInteger, description, field);
    spec.min = min;
    spec.max = max;
    return Add(spec, [field, min, max](P& p, const YamlNode& node, const ParameterNames&) {
      const std::int64_t v = node.AsInt();
      if (v < min || v > max) {
        node.Fail("expected a whole number from " + std::to_string(min) + " to " +
                  std::to_string(max) + ", found " + std::to_string(v));
      }
      p.*field = static_cast<int>(v);
    });
  }
  Schema& Flag(std::string name, std::string section, std::string description, bool P::*field) {
    return Add(
        Base(name, section, ParameterKind::kFlag, description, field),
        [field](P& p, const YamlNode& node, const ParameterNames&) { p.*field = node.AsBool(); });
  }
  Schema& Vector3(std::string name, std::string section, std::string unit, double min, double max,
                  std::string description, Eigen::Vector3d P::*field) {
    ParameterSpec spec = Base(name, section, ParameterKind::kVector3, description, field);
    spec.unit = std::move(unit);
    spec.min = min;
    spec.max = max;
    return Add(spec, [field, min, max](P& p, const YamlNode& node, const ParameterNames&) {
      const Eigen::Vector3d v = node.AsVector3();
      if ((v.array() < min).any() || (v.array() > max).any()) {
        node.Fail("expected three numbers each from " + FormatBound(min) + " to " +
                  FormatBound(max));
      }
      p.*field = v;
    });
  }
  /// A choice stored as the index of the chosen name in `choices`.
  Schema& Choice(std::string name, std::string section, std::vector<std::string> choices,
                 std::string description, int P::*field) {
    ParameterSpec spec = Base(name, section, ParameterKind::kChoice, description, field);
    spec.choices = choices;
    return Add(spec, [field, choices](P& p, const YamlNode& node, const ParameterNames&) {
      p.*field = ChoiceIndex(node, choices);
    });
  }
  /// A resource id, stored as its index in ParameterNames::resources. Required.
  Schema& Resource(std::string name, std::string section, std::string description, int P::*field) {
    ParameterSpec spec = Base(name, section, ParameterKind::kResource, description, field);
    spec.required = true;
    spec.fallback.clear();
    return Add(spec, [field](P& p, const YamlNode& node, const ParameterNames& names) {
      p.*field = ChoiceIndex(node, names.resources);
    });
  }
  Schema& Text(std::string name, std::string section, std::string description,
               std::string P::*field) {
    return Add(
        Base(name, section, ParameterKind::kText, description, field),
        [field](P& p, const YamlNode& node, const ParameterNames&) { p.*field = node.AsString(); });
  }
  /// Marks the last parameter added as required (no default).
  Schema& Required() {
    specs_.back().required = true;
    specs_.back().fallback.clear();
    return *this;
  }

  /// Reads the parameters. @throws InputError as described above.
  P Read(const ParameterSource& source, const ParameterNames& names) const {
    P p = prototype_;
    std::set<std::string> used;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      const std::optional<YamlNode> node = Find(source, specs_[i]);
      if (node) {
        readers_[i](p, *node, names);
      } else if (specs_[i].required) {
        MissingKey(source, specs_[i]);
      }
    }
    CheckKeys(source, specs_);
    return p;
  }

  const std::vector<ParameterSpec>& specs() const { return specs_; }

 private:
  using Reader = std::function<void(P&, const YamlNode&, const ParameterNames&)>;

  template <class T>
  ParameterSpec Base(const std::string& name, const std::string& section, ParameterKind kind,
                     const std::string& description, T P::*field) const {
    ParameterSpec spec;
    spec.name = name;
    spec.section = section;
    spec.kind = kind;
    spec.description = description;
    spec.fallback = FormatDefault(prototype_.*field);
    return spec;
  }
  Schema& Add(ParameterSpec spec, Reader reader) {
    specs_.push_back(std::move(spec));
    readers_.push_back(std::move(reader));
    return *this;
  }

  static std::string FormatDefault(double v) { return FormatBound(v); }
  static std::string FormatDefault(int v) { return std::to_string(v); }
  static std::string FormatDefault(bool v) { return v ? "true" : "false"; }
  static std::string FormatDefault(const std::string& v) { return v.empty() ? "" : "'" + v + "'"; }
  static std::string FormatDefault(const Eigen::Vector3d& v) {
    return "[" + FormatBound(v.x()) + ", " + FormatBound(v.y()) + ", " + FormatBound(v.z()) + "]";
  }

  P prototype_{};
  std::vector<ParameterSpec> specs_;
  std::vector<Reader> readers_;
};

}  // namespace kitchensim::control
