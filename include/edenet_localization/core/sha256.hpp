// SHA-256 (FIPS 180-4), small and dependency-free: it fingerprints weights files and
// checksums map files and bags, so nothing needs OpenSSL at run time.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace edenet {

using Sha256Digest = std::array<std::uint8_t, 32>;

Sha256Digest sha256(const void* data, std::size_t size);
std::string toHex(const Sha256Digest& digest);

}  // namespace edenet
