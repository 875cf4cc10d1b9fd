// The package's former hand-written SHA-256, kept only as bench_map's baseline for
// OpenSSL's (same run, same bytes): portable code and the x86 SHA extensions.
#include "sha256_handwritten.hpp"

#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define EDENET_SHA256_X86 1
#include <cpuid.h>
#include <immintrin.h>
#else
#define EDENET_SHA256_X86 0
#endif

namespace edenet::bench {
namespace {

constexpr std::uint32_t kRound[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
    0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
    0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
    0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
    0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
    0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
    0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
    0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
    0xc67178f2};

inline std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

// Portable compression of `blocks` consecutive 64-byte blocks.
void compressPortable(std::uint32_t h[8], const std::uint8_t* block, std::size_t blocks) {
  for (; blocks > 0; --blocks, block += 64) {
    std::uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = (std::uint32_t(block[4 * i]) << 24) | (std::uint32_t(block[4 * i + 1]) << 16) |
             (std::uint32_t(block[4 * i + 2]) << 8) | std::uint32_t(block[4 * i + 3]);
    for (int i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], k = h[7];
    for (int i = 0; i < 64; ++i) {
      const std::uint32_t t1 = k + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) +
                               kRound[i] + w[i];
      const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      k = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
    }
    h[0] += a; h[1] += b; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += k;
  }
}

#if EDENET_SHA256_X86
// The same compression with the x86 SHA extensions. The state lives in two registers,
// lanes high to low: abef = (a, b, e, f) and cdgh = (c, d, g, h), the layout
// SHA256RNDS2 works on. SHA256RNDS2(cdgh, abef, wk) runs two rounds with W[t] + K[t] from
// lanes 0 and 1 of wk and returns the new (a, b, e, f); the old (a, b, e, f) is then the
// new (c, d, g, h), so the two registers swap roles every two rounds. The schedule works
// on four words per register (lane i = W[t + i]): SHA256MSG1(W[t-16..], W[t-12..]) adds
// sigma0, the caller adds W[t-7..t-4], SHA256MSG2(that, W[t-4..t-1]) adds sigma1 and
// returns W[t..t+3].
__attribute__((target("sha,sse4.1"))) void compressShaNi(std::uint32_t h[8], const std::uint8_t* block,
                                                          std::size_t blocks) {
  // Byte order: each message word is big-endian; reverse the bytes of every 32-bit lane.
  const __m128i kSwap = _mm_set_epi8(12, 13, 14, 15, 8, 9, 10, 11, 4, 5, 6, 7, 0, 1, 2, 3);
  __m128i abef = _mm_set_epi32(static_cast<int>(h[0]), static_cast<int>(h[1]), static_cast<int>(h[4]),
                               static_cast<int>(h[5]));
  __m128i cdgh = _mm_set_epi32(static_cast<int>(h[2]), static_cast<int>(h[3]), static_cast<int>(h[6]),
                               static_cast<int>(h[7]));
  for (; blocks > 0; --blocks, block += 64) {
    const __m128i abef_in = abef, cdgh_in = cdgh;
    __m128i w[4];
    for (int i = 0; i < 4; ++i)
      w[i] = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(block + 16 * i)), kSwap);
#pragma GCC unroll 16
    for (int g = 0; g < 16; ++g) {  // rounds 4g .. 4g+3
      __m128i& cur = w[g & 3];
      if (g >= 4) {
        // cur = W[4g-16..], w[g+1] = W[4g-12..], w[g+2] = W[4g-8..], w[g+3] = W[4g-4..]
        const __m128i w7 = _mm_alignr_epi8(w[(g + 3) & 3], w[(g + 2) & 3], 4);  // W[4g-7 .. 4g-4]
        cur = _mm_sha256msg2_epu32(_mm_add_epi32(_mm_sha256msg1_epu32(cur, w[(g + 1) & 3]), w7), w[(g + 3) & 3]);
      }
      __m128i wk = _mm_add_epi32(cur, _mm_loadu_si128(reinterpret_cast<const __m128i*>(kRound + 4 * g)));
      cdgh = _mm_sha256rnds2_epu32(cdgh, abef, wk);  // cdgh now holds the new (a, b, e, f)
      wk = _mm_shuffle_epi32(wk, 0x0e);              // lanes 2, 3 down to 0, 1
      abef = _mm_sha256rnds2_epu32(abef, cdgh, wk);  // and back
    }
    abef = _mm_add_epi32(abef, abef_in);
    cdgh = _mm_add_epi32(cdgh, cdgh_in);
  }
  h[0] = static_cast<std::uint32_t>(_mm_extract_epi32(abef, 3));
  h[1] = static_cast<std::uint32_t>(_mm_extract_epi32(abef, 2));
  h[4] = static_cast<std::uint32_t>(_mm_extract_epi32(abef, 1));
  h[5] = static_cast<std::uint32_t>(_mm_extract_epi32(abef, 0));
  h[2] = static_cast<std::uint32_t>(_mm_extract_epi32(cdgh, 3));
  h[3] = static_cast<std::uint32_t>(_mm_extract_epi32(cdgh, 2));
  h[6] = static_cast<std::uint32_t>(_mm_extract_epi32(cdgh, 1));
  h[7] = static_cast<std::uint32_t>(_mm_extract_epi32(cdgh, 0));
}

// CPUID directly (clang does not know __builtin_cpu_supports("sha")): leaf 7 EBX bit 29
// is SHA, leaf 1 ECX bit 19 is SSE4.1.
bool cpuHasShaNi() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__get_cpuid(1, &a, &b, &c, &d) || !(c & (1u << 19))) return false;
  if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return false;
  return (b & (1u << 29)) != 0;
}
#else
bool cpuHasShaNi() { return false; }
#endif

}  // namespace

bool handwrittenShaNi() { return cpuHasShaNi(); }

Sha256Digest handwrittenSha256(const void* data, std::size_t size, bool sha_ni) {
  std::uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  const bool fast = sha_ni && cpuHasShaNi();
  auto compress = [&](const std::uint8_t* block, std::size_t blocks) {
#if EDENET_SHA256_X86
    if (fast) return compressShaNi(h, block, blocks);
#endif
    compressPortable(h, block, blocks);
  };
  const auto* p = static_cast<const std::uint8_t*>(data);
  const std::size_t blocks = size / 64, rest = size % 64;
  if (blocks > 0) compress(p, blocks);
  // Padding: 0x80, zeros, then the bit length big-endian in the last 8 bytes.
  std::uint8_t tail[128] = {0};
  if (rest > 0) std::memcpy(tail, p + 64 * blocks, rest);
  tail[rest] = 0x80;
  const std::size_t tail_len = rest + 9 <= 64 ? 64 : 128;
  const std::uint64_t bits = static_cast<std::uint64_t>(size) * 8;
  for (int i = 0; i < 8; ++i) tail[tail_len - 1 - i] = static_cast<std::uint8_t>(bits >> (8 * i));
  compress(tail, tail_len / 64);
  Sha256Digest out;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 4; ++j) out[4 * i + j] = static_cast<std::uint8_t>(h[i] >> (24 - 8 * j));
  return out;
}

}  // namespace edenet::bench
