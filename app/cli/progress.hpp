// A progress bar on standard error for the long commands (map, batch): items done, rate and
// time left, redrawn in place. Silent when standard error is no terminal, with --quiet, and
// for a run that ends within its first second.
#pragma once

#include <chrono>
#include <string>

namespace tipover {

class ProgressBar {
 public:
  // `what` names the items ("cells", "scenarios").
  ProgressBar(std::string what, bool quiet);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Shows `done` of `total`; meant as RunControl::progress.
  void update(long done, long total);
  // Ends the bar's line, so that what is printed next starts on a line of its own.
  void finish();

 private:
  std::string what_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tipover
