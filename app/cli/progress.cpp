#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace tipover {
namespace {

constexpr int kBarWidth = 30;

std::string duration(double seconds) {
  char text[32];
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  } else {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  }
  return text;
}

}  // namespace

ProgressBar::ProgressBar(std::string what, bool quiet)
    : what_(std::move(what)),
      enabled_(!quiet && isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::finish() {
  if (shown_) std::fputs("\n", stderr);
  shown_ = false;
  enabled_ = false;
}

void ProgressBar::update(long done, long total) {
  if (!enabled_ || total <= 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < 1.0) return;
  shown_ = true;
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const int filled = static_cast<int>(fraction * kBarWidth);
  const double rate = static_cast<double>(done) / elapsed;
  const std::string left = rate > 0.0 ? duration(static_cast<double>(total - done) / rate) : "?";
  std::fprintf(stderr, "\r[%-*s] %ld/%ld %s, %.0f/s, %s left ", kBarWidth,
               std::string(static_cast<std::size_t>(filled), '#').c_str(), done, total,
               what_.c_str(), rate, left.c_str());
  std::fflush(stderr);
}

}  // namespace tipover
