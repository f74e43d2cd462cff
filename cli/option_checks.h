#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace kitchensim::cli {

/// Validators for numbers on the command line. CLI11's own checks let NaN through (NaN > 0 is
/// false, so "not positive" is never found) and read "-1" into an unsigned seed as 2^64 - 1.
/// These read the text themselves and throw InputError("<command line>", 0, OPTION, message)
/// with the range and the unit, which the CLI prints as every other input error (exit code 2).

/// A finite number in [lo, hi] (`unit` may be empty).
CLI::Validator NumberIn(const std::string& option, double lo, double hi, const std::string& unit);
/// A whole number in [lo, hi].
CLI::Validator WholeNumberIn(const std::string& option, std::int64_t lo, std::int64_t hi);
/// A seed: a whole number in [0, 2^64 - 1], without sign and without wrapping.
CLI::Validator SeedValue(const std::string& option);

/// The longest episode a command line may ask for [s] (as a scenario's duration_s).
inline constexpr double kMaxDurationS = 1e6;

}  // namespace kitchensim::cli
