// A counter's rate between two reads (a diagnostics task's "input rate (Hz)").
#pragma once

#include <cstdint>

namespace edenet {

struct RateMeter {
  uint64_t last_count = 0;
  double last_wall = 0.0;
  /// Events per second since the previous call (0 when no time passed).
  double update(uint64_t count, double now) {
    const double elapsed = now - last_wall;
    const double rate = elapsed > 0 ? (count - last_count) / elapsed : 0.0;
    last_count = count;
    last_wall = now;
    return rate;
  }
};

}  // namespace edenet
