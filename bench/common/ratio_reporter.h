#pragma once

// A Google Benchmark reporter that keeps the median of each benchmark's repetitions, so that a
// benchmark program can print ratios between configurations measured in the same run.

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace kitchensim::bench {

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") {
        medians_[r.run_name.function_name] = r.GetAdjustedCPUTime();
        counters_[r.run_name.function_name] = r.counters;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  /// Median CPU time per iteration (robust to other load on a shared machine) of a benchmark, in
  /// the benchmark's time unit.
  double Median(const std::string& name) const {
    auto it = medians_.find(name);
    return it == medians_.end() ? 0.0 : it->second;
  }
  double Counter(const std::string& name, const std::string& counter) const {
    auto it = counters_.find(name);
    if (it == counters_.end()) return 0.0;
    auto c = it->second.find(counter);
    return c == it->second.end() ? 0.0 : static_cast<double>(c->second);
  }

 private:
  std::map<std::string, double> medians_;
  std::map<std::string, benchmark::UserCounters> counters_;
};

}  // namespace kitchensim::bench
