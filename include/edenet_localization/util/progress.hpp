// A progress bar for the offline tools: items/s and ETA on one redrawn stderr line when
// stderr is a terminal, a plain line every 10 % otherwise (CI logs stay readable).
#pragma once

#include <chrono>
#include <string>

namespace edenet {

class ProgressBar {
 public:
  ProgressBar(const std::string& label, const std::string& unit, bool enabled = true);
  /// `done` of `total` items (total 0: unknown).
  void update(size_t done, size_t total);
  /// Final line with the totals.
  void finish(size_t done);

 private:
  std::string label_, unit_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
  int last_decile_ = -1;
};

}  // namespace edenet
