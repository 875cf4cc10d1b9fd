// A seal over a whole file, checked before any parser reads it.
//
// The map file is HDF5, and libhdf5 trusts its own structures: a fuzzed map overflowed a
// heap buffer inside H5Aexists before our checksum could be compared. So the writer
// reserves HDF5's user block (the first kSealBlockSize bytes, which HDF5 skips) and, once
// the file is complete, writes there a magic, the length of the rest and the SHA-256 tree
// digest of the rest. The reader maps the file and checks the seal first; only a file
// whose every byte is as written reaches libhdf5, FLANN or our own parsing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "edenet_localization/util/sha256.hpp"

namespace edenet {

constexpr std::size_t kSealBlockSize = 512;  ///< HDF5 user blocks are powers of two >= 512

/// A file that cannot be opened or whose seal does not hold (what() is the fault alone).
class SealError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The whole file, mapped read-only, its seal checked.
struct SealedFile {
  std::shared_ptr<const void> mapping;  ///< keeps the mapping alive
  const std::uint8_t* data = nullptr;   ///< the whole file, seal block included
  std::size_t size = 0;
};

/// Writes the seal of `path` (created with a kSealBlockSize user block) for `magic` (16
/// bytes naming the format). Throws std::runtime_error naming the path.
void sealFile(const std::string& path, const char (&magic)[17]);

/// Maps `path` and checks its seal for `magic`; throws SealError with the fault.
SealedFile openSealed(const std::string& path, const char (&magic)[17]);

/// SHA-256 over the SHA-256s of consecutive 64 MiB chunks (hashed on two threads when
/// large): the same bytes give the same digest on any machine.
Sha256Digest sealDigest(const std::uint8_t* data, std::size_t size);

}  // namespace edenet
