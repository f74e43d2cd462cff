#include "cli/sweep/sweep_progress.h"

#include <cstdio>
#include <string>

namespace kitchensim::cli {
namespace {

constexpr double kTerminalPeriodS = 0.2;
constexpr double kPlainPeriodS = 5.0;
constexpr int kBarWidth = 30;

std::string Duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

}  // namespace

SweepProgress::SweepProgress(std::ostream* out, bool terminal, std::size_t total,
                             std::size_t already_done)
    : out_(out),
      terminal_(terminal),
      total_(total),
      resumed_(already_done),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void SweepProgress::Add(bool success) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (success) ++successes_;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since >= (terminal_ ? kTerminalPeriodS : kPlainPeriodS)) {
    last_draw_ = now;
    Draw(false);
  }
}

void SweepProgress::Finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  Draw(true);
}

void SweepProgress::Draw(bool final_line) {
  if (!out_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t finished = resumed_ + done_;
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - finished) / rate : 0.0;
  const double success = done_ > 0 ? 100.0 * static_cast<double>(successes_) / done_ : 0.0;
  char line[256];
  if (terminal_) {
    const int filled =
        total_ > 0 ? static_cast<int>(kBarWidth * static_cast<double>(finished) / total_) : 0;
    const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
    std::snprintf(line, sizeof(line), "\r[%s] %zu/%zu  %.2f rows/s  ETA %s  success %.1f%%",
                  bar.c_str(), finished, total_, rate, Duration(eta).c_str(), success);
    *out_ << line << (final_line ? "\n" : "") << std::flush;
  } else {
    std::snprintf(line, sizeof(line),
                  "sweep: %zu/%zu rows, %.2f rows/s, elapsed %s, ETA %s, success %.1f%%\n",
                  finished, total_, rate, Duration(elapsed).c_str(), Duration(eta).c_str(),
                  success);
    *out_ << line << std::flush;
  }
}

}  // namespace kitchensim::cli
