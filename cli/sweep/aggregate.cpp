#include "cli/sweep/aggregate.h"

#include <algorithm>
#include <map>
#include <set>

#include "cli/sweep/statistics.h"
#include "common/csv.h"
#include "common/random.h"

namespace kitchensim::cli {
namespace {

struct Outcome {
  bool known = false;
  bool success = false;
  double time_s = 0.0;
  double place_error_m = 0.0;  // of a completed episode
};

// Per episode index: the drawn parameter values and each policy's outcome.
struct EpisodeOutcomes {
  std::vector<std::string> values;
  std::vector<Outcome> by_policy;
};

struct Bin {
  std::string name, lo, hi;
  std::vector<std::int64_t> episodes;
};

// A cell as a number; a cell that is not one (empty where an episode measured nothing) is 0.
double NumberOrZero(const std::string& text) {
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    return 0.0;
  }
}

std::vector<Bin> BinsOf(std::size_t parameter, bool numeric,
                        const std::map<std::int64_t, EpisodeOutcomes>& episodes) {
  std::vector<std::pair<std::string, std::int64_t>> by_value;
  std::set<std::string> distinct;
  for (const auto& [index, e] : episodes) {
    by_value.emplace_back(e.values[parameter], index);
    distinct.insert(e.values[parameter]);
  }
  // order by value (numerically where numeric), ties by index: deterministic
  std::sort(by_value.begin(), by_value.end(), [numeric](const auto& a, const auto& b) {
    if (a.first != b.first) {
      if (numeric && NumberOrZero(a.first) != NumberOrZero(b.first)) {
        return NumberOrZero(a.first) < NumberOrZero(b.first);
      }
      return a.first < b.first;
    }
    return a.second < b.second;
  });
  std::vector<Bin> bins;
  if (!numeric || distinct.size() <= static_cast<std::size_t>(kParameterBins)) {
    for (const auto& [value, index] : by_value) {
      if (bins.empty() || bins.back().lo != value) {
        bins.push_back({value, value, value, {}});
      }
      bins.back().episodes.push_back(index);
    }
    return bins;
  }
  const std::size_t n = by_value.size();
  for (int b = 0; b < kParameterBins; ++b) {
    const std::size_t first = n * static_cast<std::size_t>(b) / kParameterBins;
    const std::size_t last = n * static_cast<std::size_t>(b + 1) / kParameterBins;
    if (first == last) continue;
    Bin bin{std::to_string(b), by_value[first].first, by_value[last - 1].first, {}};
    for (std::size_t i = first; i < last; ++i) bin.episodes.push_back(by_value[i].second);
    bins.push_back(std::move(bin));
  }
  return bins;
}

struct Scope {
  std::string parameter;
  Bin bin;
};

// Per episode index, every policy's outcome, from the rows of episodes.csv.
std::map<std::int64_t, EpisodeOutcomes> ReadOutcomes(const SweepSpec& spec,
                                                     const std::vector<EpisodeRecord>& rows) {
  const std::vector<std::string> header = EpisodeHeader(spec);
  const auto column = [&header](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t outcome_col = column(kOutcomeColumn);
  const std::size_t time_col = column(kTimeColumn);
  const std::size_t place_error_col = column(kPlaceErrorColumn);
  const std::size_t first_param = 3;
  std::map<std::int64_t, EpisodeOutcomes> episodes;
  for (const EpisodeRecord& r : rows) {
    EpisodeOutcomes& e = episodes[r.index];
    if (e.by_policy.empty()) {
      e.by_policy.resize(spec.policies.size());
      e.values.assign(r.fields.begin() + first_param,
                      r.fields.begin() + first_param + spec.parameters.size());
    }
    const auto p = static_cast<std::size_t>(
        std::find(spec.policies.begin(), spec.policies.end(), r.policy) - spec.policies.begin());
    e.by_policy[p] = {true, r.fields[outcome_col] == kSuccessOutcome,
                      NumberOrZero(r.fields[time_col]), NumberOrZero(r.fields[place_error_col])};
  }
  return episodes;
}

// All episodes, then each bin of each parameter.
std::vector<Scope> Scopes(const SweepSpec& spec,
                          const std::map<std::int64_t, EpisodeOutcomes>& episodes) {
  std::vector<Scope> scopes;
  Bin all{"all", "", "", {}};
  for (const auto& [index, e] : episodes) all.episodes.push_back(index);
  scopes.push_back({"all", all});
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    for (Bin& b : BinsOf(i, spec.parameters[i].numeric, episodes)) {
      scopes.push_back({spec.parameters[i].path, std::move(b)});
    }
  }
  return scopes;
}

// One policy over one scope, and paired against the first policy.
struct PolicyFigures {
  long n = 0, successes = 0;
  std::vector<double> times, place_errors;            // of its completed episodes
  long n_base = 0, b = 0, c = 0;                      // both ran; discordant: only base, only this
  std::vector<double> time_diffs, place_error_diffs;  // both completed: this - base
};

PolicyFigures Figures(const Scope& scope, std::size_t p,
                      const std::map<std::int64_t, EpisodeOutcomes>& episodes) {
  PolicyFigures f;
  for (const std::int64_t index : scope.bin.episodes) {
    const EpisodeOutcomes& e = episodes.at(index);
    const Outcome& o = e.by_policy[p];
    const Outcome& base = e.by_policy[0];
    if (!o.known) continue;
    ++f.n;
    if (o.success) {
      ++f.successes;
      f.times.push_back(o.time_s);
      f.place_errors.push_back(o.place_error_m);
    }
    if (p == 0 || !base.known) continue;
    ++f.n_base;
    f.b += (base.success && !o.success) ? 1 : 0;
    f.c += (!base.success && o.success) ? 1 : 0;
    if (base.success && o.success) {
      f.time_diffs.push_back(o.time_s - base.time_s);
      f.place_error_diffs.push_back(o.place_error_m - base.place_error_m);
    }
  }
  return f;
}

std::string MedianOrEmpty(const std::vector<double>& values) {
  return values.empty() ? "" : FormatDouble(Median(values));
}

std::vector<std::string> Row(const SweepSpec& spec, const Scope& scope, std::size_t p,
                             const PolicyFigures& x) {
  std::vector<std::string> f = {scope.parameter,
                                scope.bin.name,
                                scope.bin.lo,
                                scope.bin.hi,
                                spec.policies[p],
                                std::to_string(x.n),
                                std::to_string(x.successes)};
  const Interval w = WilsonInterval(x.successes, x.n);
  f.push_back(x.n > 0 ? FormatDouble(static_cast<double>(x.successes) / static_cast<double>(x.n))
                      : "");
  f.push_back(FormatDouble(w.lo));
  f.push_back(FormatDouble(w.hi));
  if (x.times.empty()) {
    f.insert(f.end(), {"", "", ""});
  } else {
    RandomStream random(DeriveSeed(
        spec.seed, "bootstrap/" + scope.parameter + "/" + scope.bin.name + "/" + spec.policies[p]));
    const Interval m = BootstrapMedianInterval(x.times, random, kBootstrapResamples);
    f.insert(f.end(), {FormatDouble(Median(x.times)), FormatDouble(m.lo), FormatDouble(m.hi)});
  }
  const bool paired = p > 0 && x.n_base > 0;
  if (!paired) {
    f.insert(f.end(), {p == 0 ? "" : spec.policies[0], "", "", "", ""});
  } else {
    // over the episodes both ran, (policy - baseline) success rate
    const double diff = static_cast<double>(x.c - x.b) / static_cast<double>(x.n_base);
    f.insert(f.end(), {spec.policies[0], FormatDouble(diff), std::to_string(x.b),
                       std::to_string(x.c), FormatDouble(McNemarP(x.b, x.c))});
  }
  f.push_back(MedianOrEmpty(x.place_errors));
  if (!paired) {
    f.insert(f.end(), {"", "", "", "", ""});
  } else {
    f.push_back(std::to_string(x.time_diffs.size()));
    for (const std::vector<double>* diffs : {&x.time_diffs, &x.place_error_diffs}) {
      f.push_back(MedianOrEmpty(*diffs));
      f.push_back(diffs->empty() ? "" : FormatDouble(WilcoxonSignedRankP(*diffs)));
    }
  }
  return f;
}

}  // namespace

std::string AggregateCsv(const SweepSpec& spec, const std::vector<EpisodeRecord>& rows) {
  const std::map<std::int64_t, EpisodeOutcomes> episodes = ReadOutcomes(spec, rows);
  std::string out = CsvRow({"parameter",
                            "bin",
                            "bin_lo",
                            "bin_hi",
                            "policy",
                            "episodes",
                            "successes",
                            "success_rate",
                            "success_lo95",
                            "success_hi95",
                            "median_time_s",
                            "median_time_lo95",
                            "median_time_hi95",
                            "baseline",
                            "diff_vs_baseline",
                            "baseline_only",
                            "policy_only",
                            "mcnemar_p",
                            "median_place_error_m",
                            "both_completed",
                            "median_time_diff_s",
                            "time_wilcoxon_p",
                            "median_place_error_diff_m",
                            "place_error_wilcoxon_p"});
  for (const Scope& scope : Scopes(spec, episodes)) {
    for (std::size_t p = 0; p < spec.policies.size(); ++p) {
      out += CsvRow(Row(spec, scope, p, Figures(scope, p, episodes)));
    }
  }
  return out;
}

}  // namespace kitchensim::cli
