#include "edenet_localization/map/file_seal.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <thread>
#include <vector>

namespace edenet {
namespace {

constexpr std::size_t kChunk = 64u << 20;
constexpr std::size_t kMagicSize = 16;

void putU64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::uint64_t getU64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

// The seal block: magic, length of what follows the block (u64 LE), chunk size (u64 LE),
// digest; zeros to the end.
void layout(std::uint8_t* block, const char* magic, std::uint64_t length, const Sha256Digest& digest) {
  std::memset(block, 0, kSealBlockSize);
  std::memcpy(block, magic, kMagicSize);
  putU64(block + 16, length);
  putU64(block + 24, kChunk);
  std::memcpy(block + 32, digest.data(), digest.size());
}

}  // namespace

Sha256Digest sealDigest(const std::uint8_t* data, std::size_t size) {
  const std::size_t chunks = std::max<std::size_t>(1, (size + kChunk - 1) / kChunk);
  std::vector<Sha256Digest> digests(chunks);
  auto hash = [&](std::size_t first) {  // every other chunk from `first`
    for (std::size_t c = first; c < chunks; c += 2) {
      const std::size_t begin = c * kChunk, n = std::min(kChunk, size - std::min(size, begin));
      digests[c] = sha256(n ? data + begin : nullptr, n);
    }
  };
  if (chunks > 1) {
    // OpenSSL can fail (out of memory): an exception is carried out of the helper thread
    // and rethrown after the join, which every path reaches.
    std::exception_ptr failed[2];
    std::thread second([&] {
      try {
        hash(1);
      } catch (...) {
        failed[1] = std::current_exception();
      }
    });
    try {
      hash(0);
    } catch (...) {
      failed[0] = std::current_exception();
    }
    second.join();
    for (const std::exception_ptr& e : failed)
      if (e) std::rethrow_exception(e);
  } else {
    hash(0);
  }
  return sha256(digests.data(), digests.size() * sizeof(Sha256Digest));
}

void sealFile(const std::string& path, const char (&magic)[17]) {
  const int fd = open(path.c_str(), O_RDWR);
  if (fd < 0) throw std::runtime_error("cannot open " + path + " to seal it");
  struct stat st {};
  bool ok = fstat(fd, &st) == 0 && static_cast<std::size_t>(st.st_size) >= kSealBlockSize;
  void* base = ok ? mmap(nullptr, st.st_size, PROT_READ, MAP_SHARED, fd, 0) : MAP_FAILED;
  ok = base != MAP_FAILED;
  std::uint8_t block[kSealBlockSize];
  if (ok) {
    const auto* bytes = static_cast<const std::uint8_t*>(base);
    const std::size_t rest = static_cast<std::size_t>(st.st_size) - kSealBlockSize;
    layout(block, magic, rest, sealDigest(bytes + kSealBlockSize, rest));
    munmap(base, st.st_size);
    ok = pwrite(fd, block, kSealBlockSize, 0) == static_cast<ssize_t>(kSealBlockSize);
  }
  close(fd);
  if (!ok) throw std::runtime_error("cannot seal " + path);
}

SealedFile openSealed(const std::string& path, const char (&magic)[17]) {
  const int fd = open(path.c_str(), O_RDONLY);
  if (fd < 0) throw SealError("cannot be read (missing?)");
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    throw SealError("cannot be read (not a regular file)");
  }
  const std::size_t size = static_cast<std::size_t>(st.st_size);
  if (size < kSealBlockSize) {
    close(fd);
    throw SealError("truncated: " + std::to_string(size) + " bytes, shorter than the seal block");
  }
  void* base = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  close(fd);  // the mapping keeps the file
  if (base == MAP_FAILED) throw SealError("cannot be mapped");
  SealedFile f;
  f.mapping = std::shared_ptr<const void>(base, [size](const void* p) { munmap(const_cast<void*>(p), size); });
  f.data = static_cast<const std::uint8_t*>(base);
  f.size = size;
#ifdef MADV_WILLNEED
  madvise(base, size, MADV_WILLNEED);
#endif
  if (std::memcmp(f.data, magic, kMagicSize) != 0) {
    throw SealError("no seal (not written by this package's writer, or an older format: rebuild it)");
  }
  const std::uint64_t length = getU64(f.data + 16);
  if (length != size - kSealBlockSize) {
    throw SealError("truncated or extended: " + std::to_string(size - kSealBlockSize) + " bytes after the seal, it says " +
                    std::to_string(length));
  }
  if (getU64(f.data + 24) != kChunk) throw SealError("seal chunk size is not " + std::to_string(kChunk));
  const Sha256Digest digest = sealDigest(f.data + kSealBlockSize, size - kSealBlockSize);
  if (std::memcmp(digest.data(), f.data + 32, digest.size()) != 0) {
    throw SealError("checksum mismatch: the file is corrupt or was edited");
  }
  return f;
}

}  // namespace edenet
