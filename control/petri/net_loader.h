#pragma once

#include <filesystem>
#include <string>

#include "control/petri/net.h"

namespace kitchensim::control::petri {

/// Reads a task net from YAML:
///
///     net: pick_and_place
///     goal: placed                    # one process called "main"; or a `processes:` list:
///     processes:
///       - {name: main, goal: placed, preemptible: true}
///       - {name: listener, goal: listening, priority: 1}
///     places:
///       - {name: localise, skill: localise_stereo, tokens: 1}   # process: defaults to the first
///       - {name: listening, skill: listen, tokens: 1, process: listener}
///       - placed                                                # a plain place by name
///     transitions:
///       - {name: located, from: [localise], to: [approach], guard: leave}
///       - {name: heard, from: [listening], to: [turn_head], guard: {event: impact_sound},
///          preempts: main}
///       - {name: to_hand, from: [approach_head], to: [approach_hand], switch: true}
///       - {name: merge, from: [{place: a, weight: 2}], to: [b]}
///
/// `guard` is `always` (the default), `leave`, `{event: NAME}` or `{condition: NAME}`.
/// `switch: true` marks an optional switch between alternatives. `preempts: P` / `resumes: P`
/// take / give back the permit of the preemptible process P (see petri::Process).
///
/// @throws InputError naming file, line and key: unknown keys, an arc to an unknown place, a
///         transition without input, an unknown process, an unreachable goal, and what
///         PetriNet's constructor rejects.
PetriNet LoadNetFile(const std::filesystem::path& path);
/// `name` stands in for the file name in messages.
PetriNet LoadNetString(const std::string& text, const std::string& name);

}  // namespace kitchensim::control::petri
