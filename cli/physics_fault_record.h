#pragma once

#include <string>

#include "cli/event_log.h"
#include "sim/physics/physics_monitor.h"

namespace kitchensim::cli {

/// Records a physics fault as the episode's outcome: a `physics` row in events.csv (kind: the
/// fault, subject: the body, value: the measured z, distance, speed or energy, detail: the
/// sentence) and the failure reason "physics: <sentence>".
/// @param outcome, failure_reason the episode summary's fields, set to failed and the reason.
void RecordPhysicsFault(const sim::PhysicsFault& fault, EventLog& events, std::string& outcome,
                        std::string& failure_reason);

/// For commands that simulate up to a time and then use the world (render, export): checks the
/// step just taken. @throws InputError `file: physics: ...` on a fault: the scenario's physics
/// broke down before that time, and nothing made from the world would mean anything.
void StopOnPhysicsFault(sim::PhysicsMonitor& monitor, const std::string& file);

/// The same for an episode simulated whole to that time (a scenario with its task): the
/// summary's failure reason as RecordPhysicsFault set it, at the episode's end time.
/// @throws InputError `file: physics: ...` when the episode failed on a physics fault.
void StopOnPhysicsFailure(const std::string& failure_reason, double time_s,
                          const std::string& file);

}  // namespace kitchensim::cli
