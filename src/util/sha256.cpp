#include "edenet_localization/util/sha256.hpp"

#include <openssl/evp.h>

#include <fstream>
#include <stdexcept>
#include <vector>

namespace edenet {
namespace {

// The SHA-256 implementation fetched once: an explicit fetch spares every init the
// provider lookup that EVP_sha256() repeats (OpenSSL 3), which counts for the many small
// digests of a map file's parts. Kept for the process's life.
const EVP_MD* sha256Method() {
  static EVP_MD* const md = EVP_MD_fetch(nullptr, "SHA256", nullptr);
  if (!md) throw std::runtime_error("OpenSSL provides no SHA-256");
  return md;
}

[[noreturn]] void opensslFailed(const char* what) { throw std::runtime_error(std::string("OpenSSL SHA-256: ") + what + " failed"); }

}  // namespace

struct Sha256::Context {
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  ~Context() { EVP_MD_CTX_free(ctx); }
};

Sha256::Sha256() : context_(std::make_unique<Context>()) {
  if (!context_->ctx) opensslFailed("EVP_MD_CTX_new");
  if (EVP_DigestInit_ex(context_->ctx, sha256Method(), nullptr) != 1) opensslFailed("EVP_DigestInit_ex");
}

Sha256::~Sha256() = default;
Sha256::Sha256(Sha256&&) noexcept = default;
Sha256& Sha256::operator=(Sha256&&) noexcept = default;

void Sha256::update(const void* data, std::size_t size) {
  if (!context_) throw std::logic_error("Sha256::update after finish");
  // An empty vector's data() may be null; OpenSSL is not asked about zero bytes at all.
  if (size == 0) return;
  if (EVP_DigestUpdate(context_->ctx, data, size) != 1) opensslFailed("EVP_DigestUpdate");
}

Sha256Digest Sha256::finish() {
  if (!context_) throw std::logic_error("Sha256::finish called twice");
  Sha256Digest out;
  unsigned int length = 0;
  const int ok = EVP_DigestFinal_ex(context_->ctx, out.data(), &length);
  context_.reset();
  if (ok != 1 || length != out.size()) opensslFailed("EVP_DigestFinal_ex");
  return out;
}

Sha256Digest sha256(const void* data, std::size_t size) {
  Sha256 s;
  s.update(data, size);
  return s.finish();
}

Sha256Digest sha256File(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " to checksum it");
  Sha256 s;
  std::vector<char> chunk(1 << 20);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    s.update(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw std::runtime_error("read error while checksumming " + path);
  return s.finish();
}

std::string toHex(const Sha256Digest& digest) {
  static const char* kHex = "0123456789abcdef";
  std::string s;
  for (std::uint8_t b : digest) {
    s += kHex[b >> 4];
    s += kHex[b & 15];
  }
  return s;
}

}  // namespace edenet
