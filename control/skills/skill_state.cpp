#include "control/skills/skill_state.h"

#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "control/skills/efficiency.h"

namespace kitchensim::control {

SkillState::SkillState(const SkillLibrary& library) : library_(&library) {
  for (const auto& rule_base : library.rule_bases()) evaluators_.emplace_back(*rule_base);

  // map every matrix entry to a slot shared by entries with the same resource and rule base
  for (const Skill& skill : library.skills()) {
    memory_.emplace_back(skill.memory);
    std::vector<std::vector<int>>& columns = slot_of_.emplace_back();
    for (const ResourceColumn& column : skill.resources) {
      std::vector<int>& rows = columns.emplace_back();
      for (const SkillResource& resource : column.cooperative) {
        int evaluator = -1;
        for (std::size_t i = 0; i < library.rule_bases().size(); ++i) {
          if (library.rule_bases()[i] == resource.rule_base) evaluator = static_cast<int>(i);
        }
        int slot = -1;
        for (std::size_t s = 0; s < slots_.size(); ++s) {
          if (slots_[s].resource == resource.id && slots_[s].evaluator == evaluator &&
              (evaluator >= 0 || slots_[s].constant_quality == resource.quality)) {
            slot = static_cast<int>(s);
          }
        }
        if (slot < 0) {
          slot = static_cast<int>(slots_.size());
          slots_.push_back(Slot{resource.id, evaluator, resource.quality, {}});
        }
        rows.push_back(slot);
      }
    }
    utilities_.push_back(SkillUtility{skill.name, 1.0, 0.0, 0.0, 0.0, {}});
  }
}

const std::vector<SkillUtility>& SkillState::Evaluate(const ResourceReadings& readings) {
  // eq. (5) once per slot
  for (Slot& slot : slots_) {
    const auto it = readings.find(slot.resource);
    const bool available = it != readings.end() && it->second.link_up && it->second.fresh;
    double quality = std::numeric_limits<double>::quiet_NaN();
    if (available && slot.evaluator < 0) {
      quality = slot.constant_quality;
    } else if (available) {
      fuzzy::RuleBaseEvaluator& evaluator = evaluators_[slot.evaluator];
      const auto& inputs = evaluator.rule_base().inputs();
      // a NaN feature (perception could not tell) must not reach the engine: with lock-range
      // fuzzylite would clamp it to the range minimum, which for noise means "noise-free"
      bool known = true;
      for (std::size_t i = 0; i < inputs.size() && known; ++i) {
        const auto feature = it->second.features.find(inputs[i].name);
        if (feature == it->second.features.end()) {
          throw InputError(evaluator.rule_base().name(), 0, inputs[i].name,
                           "resource '" + slot.resource + "' reported no feature '" +
                               inputs[i].name + "' that its rule base needs");
        }
        known = std::isfinite(feature->second);
        evaluator.SetInput(i, feature->second);
      }
      if (known) {
        evaluator.Process();
        // the first output of a rule base is the resource's quality
        quality = evaluator.Output(0);
      }
    }
    slot.result = ResourceEvaluation{slot.resource, available, quality,
                                     ResourceEfficiency(available, quality)};
  }

  // eqs. (6), (7) and (8) per skill
  for (std::size_t k = 0; k < utilities_.size(); ++k) {
    SkillUtility& u = utilities_[k];
    u.resources.clear();
    columns_scratch_.resize(slot_of_[k].size());
    for (std::size_t j = 0; j < slot_of_[k].size(); ++j) {
      columns_scratch_[j].clear();
      for (int slot : slot_of_[k][j]) {
        columns_scratch_[j].push_back(slots_[slot].result.efficiency);
        u.resources.push_back(slots_[slot].result);
      }
    }
    u.memory_factor = memory_[k].value();
    u.efficiency = SkillEfficiency(columns_scratch_, u.memory_factor);
    u.affinity = library_->affinity(k);
    u.utility = u.efficiency * u.affinity;
  }
  return utilities_;
}

bool IsFresh(double measurement_time_s, double now_s, double max_age_s) {
  return std::isfinite(measurement_time_s) && now_s - measurement_time_s <= max_age_s;
}

}  // namespace kitchensim::control
