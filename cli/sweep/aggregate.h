#pragma once

#include <string>
#include <vector>

#include "cli/sweep/episode_table.h"
#include "cli/sweep/sweep_spec.h"

namespace kitchensim::cli {

/// Number of equal-count bins of a numeric parameter with more distinct values than this; a
/// parameter with at most this many distinct values (or a non-numeric one) gets one bin per
/// value.
inline constexpr int kParameterBins = 5;
/// Bootstrap resamples for the interval of the median time.
inline constexpr int kBootstrapResamples = 1000;

/// aggregate.csv from the rows of episodes.csv. One row per scope and policy, where the scopes
/// are all episodes (parameter `all`) and each bin of each parameter. Bins hold episodes, so
/// every policy of a bin sees the same episodes (paired). Columns:
///   parameter, bin, bin_lo, bin_hi        the scope; bin_lo/hi the smallest and largest value
///   policy, episodes, successes, success_rate, success_lo95, success_hi95   Wilson interval
///   median_time_s, median_time_lo95, median_time_hi95   over successful episodes, percentile
///                                         bootstrap seeded from the sweep seed and the scope
///   baseline, diff_vs_baseline, baseline_only, policy_only, mcnemar_p
///                                         paired against the first policy of the spec:
///                                         success rate difference, discordant counts b and c,
///                                         McNemar's p (empty for the baseline itself)
///   median_place_error_m                  over successful episodes
///   both_completed, median_time_diff_s, time_wilcoxon_p, median_place_error_diff_m,
///   place_error_wilcoxon_p                paired against the first policy over the episodes
///                                         both completed: the median of (policy - baseline)
///                                         and Wilcoxon's signed-rank p, for the time and the
///                                         place error (empty for the baseline itself)
/// Depends only on the rows and the spec, so a merged sweep gives the same bytes as one run.
std::string AggregateCsv(const SweepSpec& spec, const std::vector<EpisodeRecord>& rows);

}  // namespace kitchensim::cli
