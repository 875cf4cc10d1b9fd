// SHA-256 (FIPS 180-4) from OpenSSL's libcrypto: it fingerprints weights files and
// checksums map files and bags. OpenSSL picks the CPU's SHA extensions (sha_ni, ARMv8
// crypto) at run time; the digests are the same either way. OpenSSL stays out of this
// header: callers see only these functions.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace edenet {

using Sha256Digest = std::array<std::uint8_t, 32>;

/// Incremental hashing, for data that does not fit in memory (bags of many GB).
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  void update(const void* data, std::size_t size);
  Sha256Digest finish();  ///< once; the object is spent afterwards

 private:
  struct Context;  // OpenSSL's digest context
  std::unique_ptr<Context> context_;
};

Sha256Digest sha256(const void* data, std::size_t size);
/// The SHA-256 of a whole file, read in 1 MiB chunks; throws std::runtime_error.
Sha256Digest sha256File(const std::string& path);
std::string toHex(const Sha256Digest& digest);

}  // namespace edenet
