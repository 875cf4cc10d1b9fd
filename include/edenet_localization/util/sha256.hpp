// SHA-256 (FIPS 180-4), small and dependency-free: it fingerprints weights files and
// checksums map files and bags, so nothing needs OpenSSL at run time. On x86-64 CPUs with
// the SHA extensions (sha_ni) the compression function uses them (~10x the portable code),
// chosen at run time; the portable code is the fallback. Digests are the same either way.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace edenet {

using Sha256Digest = std::array<std::uint8_t, 32>;

/// Incremental hashing, for data that does not fit in memory (bags of many GB).
class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  Sha256Digest finish();  ///< once; the object is spent afterwards

 private:
  std::uint32_t h_[8];
  std::uint8_t buf_[64] = {};
  std::size_t buffered_ = 0;
  std::uint64_t total_ = 0;
};

Sha256Digest sha256(const void* data, std::size_t size);
/// The SHA-256 of a whole file, read in 1 MiB chunks; throws std::runtime_error.
Sha256Digest sha256File(const std::string& path);
std::string toHex(const Sha256Digest& digest);

/// Whether hashing uses the CPU's SHA extensions now.
bool sha256Accelerated();
/// For tests and benchmarks: turns the SHA extensions off (false) or back on (true, where
/// the CPU has them); returns the previous setting. Process-wide.
bool setSha256Acceleration(bool on);

}  // namespace edenet
