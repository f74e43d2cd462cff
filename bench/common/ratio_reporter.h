#pragma once

// What every benchmark program shares: a Google Benchmark reporter that keeps the medians of
// each benchmark's repetitions (CPU and real time, and the counters), so that a program can print
// ratios between configurations measured in the same run, and the main() body that runs the
// benchmarks with it.

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace kitchensim::bench {

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Aggregate || r.aggregate_name != "median") continue;
      const Entry m{r.GetAdjustedCPUTime(), r.GetAdjustedRealTime(), r.counters};
      // found by function name, by "function/args" and by the full run name
      medians_[r.run_name.function_name] = m;
      if (!r.run_name.args.empty()) medians_[r.run_name.function_name + "/" + r.run_name.args] = m;
      medians_[r.run_name.str()] = m;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  /// Median CPU time per iteration (robust to other load on a shared machine), in the
  /// benchmark's time unit; 0 when there is no such benchmark. `name` is a function name,
  /// "function/args", a full run name, or else the prefix of one.
  double Median(const std::string& name) const {
    const Entry* m = Find(name);
    return m ? m->cpu : 0.0;
  }
  /// Median wall time per iteration (for benchmarks whose work runs on several threads).
  double RealMedian(const std::string& name) const {
    const Entry* m = Find(name);
    return m ? m->real : 0.0;
  }
  double Counter(const std::string& name, const std::string& counter) const {
    const Entry* m = Find(name);
    if (!m) return 0.0;
    const auto c = m->counters.find(counter);
    return c == m->counters.end() ? 0.0 : static_cast<double>(c->second);
  }

 private:
  struct Entry {
    double cpu = 0.0;
    double real = 0.0;
    benchmark::UserCounters counters;
  };
  const Entry* Find(const std::string& name) const {
    if (const auto it = medians_.find(name); it != medians_.end()) return &it->second;
    for (const auto& [key, m] : medians_) {
      if (key.rfind(name, 0) == 0) return &m;
    }
    return nullptr;
  }
  std::map<std::string, Entry> medians_;
};

/// The body of a benchmark program's main(): runs the registered benchmarks with a
/// MedianReporter, then `report(reporter)` (the program's ratios), then shuts down.
/// @param default_repetitions when > 0, every benchmark runs that many times and only its
///        aggregates are reported, unless the command line says otherwise.
template <typename Report>
int RunAndReport(int argc, char** argv, Report report, int default_repetitions = 0) {
  std::vector<char*> args(argv, argv + argc);
  std::string repetitions = "--benchmark_repetitions=" + std::to_string(default_repetitions);
  std::string aggregates = "--benchmark_report_aggregates_only=true";
  if (default_repetitions > 0) {
    // before the user's flags, which therefore win
    args.insert(args.begin() + 1, {repetitions.data(), aggregates.data()});
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  report(static_cast<const MedianReporter&>(reporter));
  benchmark::Shutdown();
  return 0;
}

}  // namespace kitchensim::bench
