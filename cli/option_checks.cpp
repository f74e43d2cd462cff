#include "cli/option_checks.h"

#include <charconv>
#include <cmath>

#include "common/input_error.h"
#include "common/message_text.h"

namespace kitchensim::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";

[[noreturn]] void Fail(const std::string& option, const std::string& expected,
                       const std::string& text) {
  throw InputError(kCommandLine, 0, option, "expected " + expected + ", found " + QuoteInput(text));
}

}  // namespace

CLI::Validator NumberIn(const std::string& option, double lo, double hi, const std::string& unit) {
  return CLI::Validator(
      [=](std::string& text) {
        const std::string expected = "a number in " + FormatRange(lo, hi, unit);
        double value = 0.0;
        const char* begin = text.data() + (!text.empty() && text.front() == '+' ? 1 : 0);
        const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
            !std::isfinite(value) || value < lo || value > hi) {
          Fail(option, expected, text);
        }
        return std::string();
      },
      "NUMBER in " + FormatRange(lo, hi, unit));
}

CLI::Validator WholeNumberIn(const std::string& option, std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [=](std::string& text) {
        const std::string expected =
            "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        std::int64_t value = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || value < lo ||
            value > hi) {
          Fail(option, expected, text);
        }
        return std::string();
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

CLI::Validator SeedValue(const std::string& option) {
  return CLI::Validator(
      [=](std::string& text) {
        std::uint64_t value = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
          Fail(option, "a seed, a whole number in [0, 18446744073709551615]", text);
        }
        return std::string();
      },
      "SEED in [0, 2^64 - 1]");
}

}  // namespace kitchensim::cli
