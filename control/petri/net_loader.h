#pragma once

#include <filesystem>
#include <string>

#include "common/yaml_node.h"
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
/// `guard` is `always` (the default), `leave`, `{event: NAME}` or `{condition: NAME, ...}` (the
/// condition's parameters beside its name). `switch: true` marks an optional switch between
/// alternatives, `min_dwell_s` its dwell time. `preempts: P` / `resumes: P` take / give back the
/// permit of the preemptible process P (see petri::Process). `inhibitors: [places]` are
/// inhibitor arcs, `priority: N` a fixed priority among competing transitions. `completes: true`
/// says firing it completes its input places' skills (the default for a leave guard; every
/// other transition aborts them: their memory factors fall). `needs_utility: true` says a lone
/// way on waits while its skill's E*a is 0 (in a conflict every alternative does).
///
/// A task file is a net with the task layer's sections beside it (skills, resources, robot,
/// hearing, association, policies, conditions) and `effects` on transitions; this loader reads the
/// net and leaves those to control/task/task_definition.h.
///
/// @throws InputError naming file, line and key: unknown keys, an arc to an unknown place, a
///         transition without input, an unknown process, an unreachable goal, and what
///         PetriNet's constructor rejects.
PetriNet LoadNetFile(const std::filesystem::path& path);
/// `name` stands in for the file name in messages.
PetriNet LoadNetString(const std::string& text, const std::string& name);
/// From a parsed file.
PetriNet LoadNet(const YamlNode& root);

}  // namespace kitchensim::control::petri
