// bench_map's baseline for OpenSSL's SHA-256: the package's former hand-written code.
#pragma once

#include <cstddef>

#include "edenet_localization/util/sha256.hpp"

namespace edenet::bench {

/// Whether this CPU has the x86 SHA extensions the hand-written code can use.
bool handwrittenShaNi();
/// One-shot SHA-256 with the hand-written code: the SHA extensions (where the CPU has
/// them) when `sha_ni`, else the portable code.
Sha256Digest handwrittenSha256(const void* data, std::size_t size, bool sha_ni);

}  // namespace edenet::bench
