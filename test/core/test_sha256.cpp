// SHA-256 (OpenSSL behind edenet::Sha256) against the published FIPS 180-4 vectors and
// hashlib values at the padding boundaries (55/56 bytes: one or two final blocks; 64,
// 119/120), and the streaming API fed in pieces of every size against the one-shot digest.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/util/sha256.hpp"

namespace {
std::string hex(const std::string& s) { return edenet::toHex(edenet::sha256(s.data(), s.size())); }
}  // namespace

TEST(Sha256, PublishedVectors) {
  EXPECT_EQ(hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// An empty vector's data() is null: hashing it must be a no-op, not a memcpy from null
// (undefined behaviour that UBSan reports; writeMapFile hashes the empty index of a
// linear map). Fails under `make sanitize` without the guard.
TEST(Sha256, NullPointerWithZeroBytesIsANoOp) {
  edenet::Sha256 h;
  h.update(nullptr, 0);
  h.update("ab", 2);  // a partial block buffered
  h.update(nullptr, 0);
  h.update("c", 1);
  EXPECT_EQ(edenet::toHex(h.finish()), hex("abc"));
  EXPECT_EQ(edenet::toHex(edenet::sha256(nullptr, 0)), hex(""));
}

TEST(Sha256, PaddingBoundaries) {
  EXPECT_EQ(hex(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(hex(std::string(56, 'a')), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(hex(std::string(63, 'a')), "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34");
  EXPECT_EQ(hex(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
  EXPECT_EQ(hex(std::string(119, 'a')), "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb");
  EXPECT_EQ(hex(std::string(120, 'a')), "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c");
}

TEST(Sha256, IncrementalAndFileEqualOneShot) {
  std::string data;
  for (int i = 0; i < 100000; ++i) data += static_cast<char>((i * 7919) & 0xff);
  const edenet::Sha256Digest once = edenet::sha256(data.data(), data.size());
  for (size_t chunk : {size_t(1), size_t(63), size_t(64), size_t(65), size_t(4096)}) {
    edenet::Sha256 s;
    for (size_t at = 0; at < data.size(); at += chunk) s.update(data.data() + at, std::min(chunk, data.size() - at));
    EXPECT_EQ(s.finish(), once) << "chunk " << chunk;
  }
  const std::string path = "/tmp/edenet_sha256_test_" + std::to_string(getpid());
  std::ofstream(path, std::ios::binary) << data;
  EXPECT_EQ(edenet::sha256File(path), once);
  std::remove(path.c_str());
  EXPECT_THROW(edenet::sha256File("/nonexistent/file"), std::runtime_error);
}

// Streaming: random piece sizes (empty pieces, pieces shorter and longer than a block,
// unaligned starts) give the one-shot digest; a moved hasher goes on; a spent one refuses.
TEST(Sha256, RandomPiecesEqualOneShot) {
  std::mt19937 rng(20240611);
  std::vector<uint8_t> data(300000);
  for (uint8_t& b : data) b = static_cast<uint8_t>(rng());
  std::uniform_int_distribution<size_t> piece(0, 300);
  for (int round = 0; round < 20; ++round) {
    const size_t start = round % 7, len = data.size() - start;
    const edenet::Sha256Digest expected = edenet::sha256(data.data() + start, len);
    edenet::Sha256 s;
    for (size_t at = 0; at < len;) {
      const size_t n = std::min(round % 2 ? piece(rng) * 100 : piece(rng), len - at);
      s.update(data.data() + start + at, n);
      at += n;
      if (at == len / 2) {
        edenet::Sha256 moved = std::move(s);
        s = std::move(moved);
      }
    }
    EXPECT_EQ(s.finish(), expected) << "round " << round;
  }
  edenet::Sha256 spent;
  spent.finish();
  EXPECT_THROW(spent.update("a", 1), std::logic_error);
  EXPECT_THROW(spent.finish(), std::logic_error);
}
