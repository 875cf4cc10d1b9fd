// Per-reason fault counters on a diagnostics status: one "<prefix><reason>" key each.
#pragma once

#include <diagnostic_updater/DiagnosticStatusWrapper.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <string>

namespace edenet::node {

/// Adds counts[f] as "<prefix><name(f)>" for every fault but the first (kNone); returns the total.
template <typename Fault, size_t N>
uint64_t addFaultCounts(diagnostic_updater::DiagnosticStatusWrapper& status, const std::string& prefix,
                        const std::array<std::atomic<uint64_t>, N>& counts, const char* (*name)(Fault)) {
  uint64_t total = 0;
  for (size_t f = 1; f < N; ++f) {
    const uint64_t n = counts[f];
    total += n;
    status.add(prefix + name(static_cast<Fault>(f)), n);
  }
  return total;
}

}  // namespace edenet::node
