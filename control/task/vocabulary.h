#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "control/task/motion_controller.h"
#include "control/task/parameters.h"
#include "control/task/task_condition.h"

namespace kitchensim::control {

/// The discrete events a transition guard can wait for (`guard: {event: NAME}`).
enum class TaskEvent {
  kSound,         ///< a sound that is not the robot's own, at its onset
  kSoundRefined,  ///< the current sound's final report changed its class
};

/// One registered name of the vocabulary: what it does, its typed parameters, and how it is
/// built from the parameters written in a file.
template <class T>
struct VocabularyEntry {
  std::string name;
  std::string description;
  std::vector<ParameterSpec> parameters;
  /// Controllers: the frame (monogram letter) their set-points are expressed in; a skill's
  /// `control_frame`, when written, must name it.
  std::string frame;
  std::function<std::unique_ptr<const T>(const ParameterSource&, const ParameterNames&)> build;
};

/// What C++ offers a task, by name (DESIGN.md "The task layer is data"): the hybrid-motion
/// controllers of skills (HM), the conditions of leave conditions and guards, the effects of
/// transitions, and the events. Task nets and skill files bind these names with parameters;
/// every name and parameter is checked when a task loads, with the known names in the error.
/// Built once (StandardVocabulary()) and passed to the loaders; no global registry.
class Vocabulary {
 public:
  void Add(VocabularyEntry<MotionController> entry) { controllers_.push_back(std::move(entry)); }
  void Add(VocabularyEntry<TaskCondition> entry) { conditions_.push_back(std::move(entry)); }
  void Add(VocabularyEntry<TaskEffect> entry) { effects_.push_back(std::move(entry)); }

  /// Registers T (constructed from its parameter struct P) under `name` with `schema`.
  template <class T, class Base, class P>
  void Register(std::string name, std::string description, Schema<P> schema,
                std::string frame = "") {
    VocabularyEntry<Base> entry{
        std::move(name), std::move(description), schema.specs(), std::move(frame), {}};
    entry.build = [schema](const ParameterSource& source, const ParameterNames& names) {
      return std::unique_ptr<const Base>(std::make_unique<const T>(schema.Read(source, names)));
    };
    Add(std::move(entry));
  }

  /// Builds the entry named by `name` (a scalar node) from `source`.
  /// @throws InputError at `name` for an unknown name (listing the known ones), or from the
  ///         parameters.
  std::unique_ptr<const MotionController> BuildController(const YamlNode& name,
                                                          const ParameterSource& source,
                                                          const ParameterNames& names) const;
  std::unique_ptr<const TaskCondition> BuildCondition(const YamlNode& name,
                                                      const ParameterSource& source,
                                                      const ParameterNames& names) const;
  std::unique_ptr<const TaskEffect> BuildEffect(const YamlNode& name, const ParameterSource& source,
                                                const ParameterNames& names) const;
  /// @throws InputError at `name` for an unknown event.
  TaskEvent Event(const YamlNode& name) const;

  /// The controller called `name`, or null.
  const VocabularyEntry<MotionController>* FindController(const std::string& name) const;

  const std::vector<VocabularyEntry<MotionController>>& controllers() const { return controllers_; }
  const std::vector<VocabularyEntry<TaskCondition>>& conditions() const { return conditions_; }
  const std::vector<VocabularyEntry<TaskEffect>>& effects() const { return effects_; }
  /// (name, description) of every event.
  std::vector<std::pair<std::string, std::string>> events() const;

 private:
  std::vector<VocabularyEntry<MotionController>> controllers_;
  std::vector<VocabularyEntry<TaskCondition>> conditions_;
  std::vector<VocabularyEntry<TaskEffect>> effects_;
};

/// Every controller, condition, effect and event kitchensim offers (control/task/vocabulary/).
Vocabulary StandardVocabulary();

/// The vocabulary as text: one section per kind, each entry with its description and its
/// parameters with kinds, units, ranges and defaults (`kitchensim vocabulary`).
std::string DescribeVocabulary(const Vocabulary& vocabulary);

}  // namespace kitchensim::control
