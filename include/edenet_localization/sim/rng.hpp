// Deterministic random numbers for the simulator. std::normal_distribution & co. are
// implementation-defined (libstdc++ and libc++ give different streams), so a world would
// differ between compilers; everything here is specified bit for bit.
#pragma once

#include <cmath>
#include <cstdint>

namespace edenet::sim {

/// SplitMix64: seeds independent streams from (seed, stream id).
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// xoshiro256** (Blackman & Vigna): fast, 2^256 period, passes BigCrush.
class Rng {
 public:
  explicit Rng(uint64_t seed, uint64_t stream = 0) {
    uint64_t x = splitmix64(seed ^ splitmix64(stream + 0x632BE59BD9B4E019ull));
    for (uint64_t& w : s_) w = x = splitmix64(x);
  }
  uint64_t next() {
    const uint64_t r = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return (next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Integer in [0, n).
  int below(int n) { return static_cast<int>(uniform() * n); }
  bool chance(double p) { return uniform() < p; }
  /// Standard normal, Box-Muller (exact, for set-up work).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  /// Fast approximately normal (Irwin-Hall of four 16-bit uniforms, unit variance,
  /// tails cut at +-3.46 sigma): per-sample thermal noise without log/cos.
  float fastNormal() {
    const uint64_t r = next();
    const int sum = static_cast<int>(r & 0xFFFF) + static_cast<int>((r >> 16) & 0xFFFF) +
                    static_cast<int>((r >> 32) & 0xFFFF) + static_cast<int>(r >> 48);
    // Mean 2 * 65535, variance 4 * 65536^2 / 12.
    return static_cast<float>((sum - 131070) * (1.7320508075688772 / 65536.0));
  }
  /// Poisson-process waiting time with the given rate (1/s), for event scheduling.
  double exponential(double rate) { return -std::log(1.0 - uniform()) / rate; }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace edenet::sim
