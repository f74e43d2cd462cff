#include "cli/physics_fault_record.h"

#include "common/input_error.h"
#include "common/message_text.h"

namespace kitchensim::cli {

void RecordPhysicsFault(const sim::PhysicsFault& fault, EventLog& events, std::string& outcome,
                        std::string& failure_reason) {
  events.Add({fault.time_s, "physics", fault.kind_name(), fault.node, "", fault.value, fault.p_W,
              fault.reason});
  outcome = "failed";
  failure_reason = "physics: " + fault.reason;
}

void StopOnPhysicsFault(sim::PhysicsMonitor& monitor, const std::string& file) {
  if (const auto fault = monitor.Check()) {
    throw InputError(file, 0, "physics",
                     "at t = " + FormatNumber(fault->time_s) + " s " + fault->reason +
                         ": the simulation broke down before the requested time");
  }
}

}  // namespace kitchensim::cli
