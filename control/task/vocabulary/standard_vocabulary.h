#pragma once

// The standard task vocabulary, registered by StandardVocabulary() (control/task/vocabulary.h).
// Each file registers one family; `kitchensim vocabulary` prints the result.

namespace kitchensim::control {
class Vocabulary;
namespace vocabulary {

/// hold, look_for_object, head_look_at, head_scan, report (look_controllers.cpp).
void RegisterLookControllers(Vocabulary& vocabulary);
/// cartesian_servo, vertical_correction, lateral_correction, transport, retreat
/// (arm_controllers.cpp).
void RegisterArmControllers(Vocabulary& vocabulary);
/// grasp, touch_probe, guarded_move, place_blind (hand_controllers.cpp).
void RegisterHandControllers(Vocabulary& vocabulary);
/// Every condition (conditions.cpp).
void RegisterConditions(Vocabulary& vocabulary);
/// Every effect (effects.cpp).
void RegisterEffects(Vocabulary& vocabulary);

}  // namespace vocabulary
}  // namespace kitchensim::control
