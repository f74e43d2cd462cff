#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fl {
class Engine;
}

namespace kitchensim::control::fuzzy {

/// The rule-file languages fuzzylite 6 reads: its own FLL, MATLAB's FIS and IEC 61131-7 FCL.
enum class RuleFormat { kFll, kFis, kFcl };

/// One input or output variable of a rule base: its name, its range and its linguistic terms.
struct FuzzyVariable {
  std::string name;
  double minimum = 0.0;
  double maximum = 0.0;
  std::vector<std::string> terms;
  bool lock_range = false;  ///< values outside [minimum, maximum] are clamped into it
};

/// Crisp values by variable name.
using FuzzyValues = std::map<std::string, double>;

class RuleBaseEvaluator;

/// A fuzzy rule base (sec. 4.2) loaded once from a rule file: the model. It is immutable after
/// loading and may be shared read-only between threads.
///
/// fuzzylite engines keep the last inputs, activations and outputs inside their variables, so a
/// loaded engine is never processed directly. Evaluate() works on a fresh copy of the engine for
/// every call (thread-safe, about a microsecond per variable: right for the CLI and for tests);
/// the control tick instead keeps one RuleBaseEvaluator per rule base and episode, which copies
/// the engine once and is then as fast as fuzzylite itself.
class RuleBase {
 public:
  /// Loads a rule file; the format follows the extension (.fll, .fis, .fcl).
  /// @throws InputError naming the file and, where it can be found, the line of the fault: an
  ///         unreadable file, an unknown extension, a syntax error, a rule that names an unknown
  ///         variable or term, an engine that is not ready (no inputs, outputs or rules).
  static RuleBase LoadFile(const std::filesystem::path& path);
  /// Loads rule text; `name` stands in for the file name in messages.
  /// @throws InputError as LoadFile().
  static RuleBase LoadString(const std::string& text, RuleFormat format, const std::string& name);

  RuleBase(RuleBase&&) noexcept;
  RuleBase& operator=(RuleBase&&) noexcept;
  ~RuleBase();

  /// The file (or pseudo-name) the rule base came from.
  const std::string& name() const { return name_; }
  const std::vector<FuzzyVariable>& inputs() const { return inputs_; }
  const std::vector<FuzzyVariable>& outputs() const { return outputs_; }
  /// Index of the input called `name`, or -1.
  int InputIndex(const std::string& name) const;
  /// Index of the output called `name`, or -1.
  int OutputIndex(const std::string& name) const;

  /// Evaluates every output for crisp `inputs` (one value per input variable, by name). Inputs
  /// outside a variable's range are clamped when the file sets `lock-range: true`. An output for
  /// which no rule fired is the output's `default` (NaN unless the file says otherwise).
  /// Thread-safe. @throws InputError when an input is missing, unknown or not finite.
  FuzzyValues Evaluate(const FuzzyValues& inputs) const;

  /// A private engine for one episode (or one thread). @see RuleBaseEvaluator.
  RuleBaseEvaluator NewEvaluator() const;

 private:
  RuleBase(std::unique_ptr<fl::Engine> engine, std::string name);
  friend class RuleBaseEvaluator;

  std::unique_ptr<fl::Engine> engine_;  // the prototype: copied, never processed
  std::string name_;
  std::vector<FuzzyVariable> inputs_;
  std::vector<FuzzyVariable> outputs_;
};

/// A working copy of a RuleBase's engine: per-episode state, not to be shared between threads.
/// Inputs are set by index (the order of RuleBase::inputs()) so that a control tick does no
/// string lookups.
class RuleBaseEvaluator {
 public:
  explicit RuleBaseEvaluator(const RuleBase& rule_base);
  RuleBaseEvaluator(RuleBaseEvaluator&&) noexcept;
  RuleBaseEvaluator& operator=(RuleBaseEvaluator&&) noexcept;
  ~RuleBaseEvaluator();

  /// @pre index < number of inputs.
  void SetInput(std::size_t index, double value);
  /// Runs the inference on the inputs set so far.
  void Process();
  /// @pre index < number of outputs; valid after Process().
  double Output(std::size_t index) const;
  /// Sets inputs by name, processes and returns every output. @throws InputError as
  /// RuleBase::Evaluate().
  FuzzyValues Evaluate(const FuzzyValues& inputs);

  const RuleBase& rule_base() const { return *rule_base_; }

 private:
  const RuleBase* rule_base_;
  std::unique_ptr<fl::Engine> engine_;
};

/// The format for a file name's extension (case-insensitive). @throws InputError otherwise.
RuleFormat RuleFormatForPath(const std::filesystem::path& path);

}  // namespace kitchensim::control::fuzzy
