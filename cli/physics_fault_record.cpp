#include "cli/physics_fault_record.h"

#include "common/input_error.h"
#include "common/message_text.h"

namespace kitchensim::cli {
namespace {

constexpr const char* kPhysicsPrefix = "physics: ";

[[noreturn]] void ThrowBrokeDown(const std::string& file, double time_s,
                                 const std::string& reason) {
  throw InputError(file, 0, "physics",
                   "at t = " + FormatNumber(time_s) + " s " + reason +
                       ": the simulation broke down before the requested time");
}

}  // namespace

void RecordPhysicsFault(const sim::PhysicsFault& fault, EventLog& events, std::string& outcome,
                        std::string& failure_reason) {
  events.Add({fault.time_s, "physics", fault.kind_name(), fault.node, "", fault.value, fault.p_W,
              fault.reason});
  outcome = "failed";
  failure_reason = kPhysicsPrefix + fault.reason;
}

void StopOnPhysicsFault(sim::PhysicsMonitor& monitor, const std::string& file) {
  if (const auto fault = monitor.Check()) ThrowBrokeDown(file, fault->time_s, fault->reason);
}

void StopOnPhysicsFailure(const std::string& failure_reason, double time_s,
                          const std::string& file) {
  const std::string prefix = kPhysicsPrefix;
  if (failure_reason.compare(0, prefix.size(), prefix) == 0) {
    ThrowBrokeDown(file, time_s, failure_reason.substr(prefix.size()));
  }
}

}  // namespace kitchensim::cli
