#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim fuzzy RULES --set NAME=VALUE ... [--table NAME=FROM:TO:STEPS] [--out FILE]`:
/// evaluates a fuzzy rule base (FLL, FIS or FCL) for the given inputs and prints its outputs as
/// `name = value` lines; with --table it sweeps one input over STEPS evenly spaced values from
/// FROM to TO (both included) and writes CSV (the input, then every output) to standard output
/// or, atomically, to --out. Rule-file faults, unknown or missing inputs and malformed values are
/// input errors (exit code 2).
void AddFuzzyCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
