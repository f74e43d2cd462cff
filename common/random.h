#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace kitchensim {

/// A 64-bit seed derived from a parent seed and a stream name (FNV-1a of the name mixed with
/// splitmix64). Independent of thread count, order and platform: the basis of determinism.
std::uint64_t DeriveSeed(std::uint64_t parent_seed, std::string_view name);
/// A seed derived from a parent seed and an index (an episode number, an impact number).
std::uint64_t DeriveSeed(std::uint64_t parent_seed, std::uint64_t index);

/// The one kind of random engine used for every draw in an episode. Streams are derived by name
/// so that adding draws to one subsystem never shifts another subsystem's numbers.
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : seed_(seed), engine_(seed) {}

  /// A child stream whose seed depends only on this stream's seed and `name`.
  RandomStream Derive(std::string_view name) const { return RandomStream(DeriveSeed(seed_, name)); }

  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi);
  /// Normal with mean and standard deviation.
  double Normal(double mean, double stddev);
  /// Uniform integer in [lo, hi].
  std::int64_t Integer(std::int64_t lo, std::int64_t hi);
  /// True with probability p.
  bool Bernoulli(double p);

  std::uint64_t seed() const { return seed_; }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
};

}  // namespace kitchensim
