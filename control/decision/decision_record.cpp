#include "control/decision/decision_record.h"

#include <cmath>
#include <cstdio>

#include "common/csv.h"

namespace kitchensim::control::decision {
namespace {

std::string Short(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return "inf";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", v);
  return buffer;
}

std::string DescribeCandidate(const Candidate& c, DecisionPolicy policy) {
  const std::string name = c.transition.empty() ? std::string("stay") : c.transition;
  std::string text = name + " (" + c.target + " E*a=" + Short(c.utility);
  if (policy == DecisionPolicy::kGlobal) text += " cost=" + Short(c.path_cost);
  return text + ")";
}

}  // namespace

const char* ToString(DecisionPolicy policy) {
  return policy == DecisionPolicy::kLocal ? "local" : "global";
}

std::string DescribeDecision(const DecisionRecord& record) {
  std::string text = std::string(ToString(record.policy)) + " at " + record.place + ": ";
  if (record.chosen < 0) return text + record.reason;
  text += DescribeCandidate(record.candidates[record.chosen], record.policy);
  std::string others;
  for (std::size_t i = 0; i < record.candidates.size(); ++i) {
    if (static_cast<int>(i) == record.chosen) continue;
    others += (others.empty() ? "" : ", ") + DescribeCandidate(record.candidates[i], record.policy);
  }
  if (!others.empty()) text += " over " + others;
  if (!record.reason.empty()) text += "; " + record.reason;
  return text;
}

std::vector<std::string> DecisionCsvHeader() {
  return {"time_s",  "policy",    "place",    "chosen", "target",
          "utility", "path_cost", "compared", "reason"};
}

std::vector<std::string> DecisionCsvFields(const DecisionRecord& record) {
  const Candidate none;
  const Candidate& c = record.chosen >= 0 ? record.candidates[record.chosen] : none;
  std::string compared;
  for (const Candidate& other : record.candidates) {
    compared +=
        (compared.empty() ? "" : ";") +
        (other.transition.empty() ? std::string("stay") : other.transition) + "=" +
        FormatDouble(record.policy == DecisionPolicy::kGlobal ? other.path_cost : other.utility);
  }
  return {FormatDouble(record.time_s),
          ToString(record.policy),
          record.place,
          c.transition.empty() ? std::string("stay") : c.transition,
          c.target,
          FormatDouble(c.utility),
          FormatDouble(c.path_cost),
          compared,
          record.reason};
}

}  // namespace kitchensim::control::decision
