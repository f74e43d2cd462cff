#include "common/random.h"

#include <cmath>

namespace kitchensim {
namespace {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The engine's raw output mapped to [0, 1) with 53 bits: std::uniform_real_distribution's
// algorithm is implementation-defined, this is not.
double UnitInterval(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

std::uint64_t DeriveSeed(std::uint64_t parent_seed, std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return SplitMix64(parent_seed ^ SplitMix64(h));
}

std::uint64_t DeriveSeed(std::uint64_t parent_seed, std::uint64_t index) {
  return SplitMix64(parent_seed ^ SplitMix64(index + 0x632be59bd9b4e019ULL));
}

double RandomStream::Uniform(double lo, double hi) {
  return lo + (hi - lo) * UnitInterval(engine_);
}

double RandomStream::Normal(double mean, double stddev) {
  // Box-Muller on our own uniforms, so the numbers do not depend on the standard library.
  double u1 = UnitInterval(engine_);
  while (u1 <= 0.0) u1 = UnitInterval(engine_);
  const double u2 = UnitInterval(engine_);
  return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

std::int64_t RandomStream::Integer(std::int64_t lo, std::int64_t hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  if (span == 0) return static_cast<std::int64_t>(engine_());
  // rejection sampling keeps the draw unbiased
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return lo + static_cast<std::int64_t>(x % span);
}

bool RandomStream::Bernoulli(double p) { return UnitInterval(engine_) < p; }

}  // namespace kitchensim
