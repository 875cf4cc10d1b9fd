#include "edenet_localization/util/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace edenet {

ProgressBar::ProgressBar(const std::string& label, const std::string& unit, bool enabled)
    : label_(label), unit_(unit), enabled_(enabled), tty_(isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressBar::update(size_t done, size_t total) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double fraction = total ? static_cast<double>(done) / total : 0.0;
  if (tty_) {
    if (std::chrono::duration<double>(now - last_).count() < 0.2 && done < total) return;
    last_ = now;
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r%s [%s%s] %3.0f%% %zu/%zu %s, %.0f %s/s, ETA %.0f s ", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '-').c_str(), 100 * fraction, done,
                 total, unit_.c_str(), rate, unit_.c_str(), rate > 0 ? (total - done) / rate : 0.0);
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %3d%% (%zu/%zu %s, %.0f %s/s)\n", label_.c_str(), decile * 10, done, total,
                 unit_.c_str(), rate, unit_.c_str());
  }
  std::fflush(stderr);
}

void ProgressBar::finish(size_t done) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%s: %zu %s in %.1f s (%.0f %s/s)\n", tty_ ? "\n" : "", label_.c_str(), done, unit_.c_str(),
               elapsed, elapsed > 0 ? done / elapsed : 0.0, unit_.c_str());
}

}  // namespace edenet
