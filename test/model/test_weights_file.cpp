// The weights-file reader refuses every damaged or mismatched file with an error that
// names the file and the fault: truncation at every length, flipped bytes, wrong version,
// wrong tensor shape, and an engine request that disagrees with the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <utility>

#include "edenet_localization/model/edenet.hpp"
#include "edenet_localization/model/random_weights.hpp"

namespace {

const char* kName = "fixture.edenet";

// A small aggregation layer keeps the file (and the per-case SHA-256) small: ~90 kB.
edenet::EdenetArch fileArch() {
  edenet::EdenetArch a = edenet::random_weights::smallArch();
  a.descriptor_dim = 8;
  return a;
}

std::string errorOf(const std::vector<std::uint8_t>& bytes) {
  try {
    edenet::parseWeightsFile(kName, bytes);
  } catch (const edenet::WeightsFileError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(WeightsFile, ValidFileParses) {
  const auto a = fileArch();
  const auto tensors = edenet::random_weights::randomTensors(a, 1);
  const auto bytes = edenet::random_weights::encodeWeights(a, tensors);
  const edenet::WeightsFile w = edenet::parseWeightsFile(kName, bytes);
  EXPECT_EQ(w.version, 1u);
  EXPECT_EQ(w.arch.kernel_sizes, a.kernel_sizes);
  EXPECT_EQ(w.arch.embeddingDim(), 8 * 8 * (9 + 10 + 11));
  EXPECT_EQ(w.preprocess.time_zero_mode, edenet::TimeZeroMode::kFirstBreakCommon);
  EXPECT_DOUBLE_EQ(w.preprocess.crop_end_ns, 32.0);
  EXPECT_EQ(w.tensors.size(), tensors.size());
  for (const auto& [name, t] : tensors) EXPECT_EQ(w.tensor(name).data, t.data) << name;
  EXPECT_EQ(edenet::toHex(w.fingerprint),
            edenet::toHex(edenet::sha256(bytes.data(), bytes.size() - 32)));
}

// Files from before the AGC (and background removal) lack their keys and read as trained
// without them; a file that has them carries them into its canonical preprocessing (what the
// engine compares a request with); a bad value is named.
TEST(WeightsFile, LaterPreprocessingKeysReadAsOffWhenAbsentAndAsWrittenWhenPresent) {
  const auto a = fileArch();
  const auto tensors = edenet::random_weights::randomTensors(a, 1);
  const edenet::WeightsFile old = edenet::parseWeightsFile(kName, edenet::random_weights::encodeWeights(a, tensors));
  EXPECT_EQ(old.preprocess.agc_window_ns, 0.0);
  EXPECT_EQ(old.preprocess.background_window, 0);
  EXPECT_EQ(old.preprocess.canonical(), edenet::PreprocessConfig{}.canonical());
  const edenet::WeightsFile agc = edenet::parseWeightsFile(
      kName, edenet::random_weights::encodeWeights(a, tensors, 1, "zscore",
                                                   "\"agc_window_ns\": 20.0, \"agc_max_gain\": 3.0, "));
  EXPECT_EQ(agc.preprocess.agc_window_ns, 20.0);
  EXPECT_EQ(agc.preprocess.agc_max_gain, 3.0);
  EXPECT_TRUE(contains(agc.preprocess.canonical(), ";agc_window_ns=20;agc_max_gain=3;"));
  const std::string e = errorOf(edenet::random_weights::encodeWeights(a, tensors, 1, "zscore",
                                                                      "\"agc_window_ns\": 20.0, \"agc_max_gain\": 0.5, "));
  EXPECT_TRUE(contains(e, kName) && contains(e, "agc_max_gain = 0.5")) << e;
}

TEST(WeightsFile, TruncatedAnywhereIsRefused) {
  const auto bytes = edenet::random_weights::randomWeightsBytes(fileArch(), 2);
  int checked = 0;
  for (std::size_t len = 0; len < bytes.size(); len += (len < 4096 ? 1 : 997)) {
    const std::string e = errorOf(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + len));
    ASSERT_TRUE(contains(e, kName) && contains(e, "truncated")) << "length " << len << ": '" << e << "'";
    ++checked;
  }
  EXPECT_GT(checked, 4000);
  const std::string e = errorOf(std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 1));
  EXPECT_TRUE(contains(e, "truncated")) << e;
}

TEST(WeightsFile, FlippedByteAnywhereIsRefused) {
  const auto bytes = edenet::random_weights::randomWeightsBytes(fileArch(), 3);
  const std::size_t header_end = 16 + (bytes[12] | (bytes[13] << 8) | (bytes[14] << 16) | (bytes[15] << 24));
  for (std::size_t pos = 0; pos < bytes.size(); pos += (pos < header_end ? 1 : 331)) {
    for (std::uint8_t mask : {0x01, 0x80}) {
      auto bad = bytes;
      bad[pos] ^= mask;
      const std::string e = errorOf(bad);
      ASSERT_TRUE(contains(e, kName)) << "byte " << pos << " ^ " << int(mask) << " was accepted";
      if (pos >= header_end) {
        ASSERT_TRUE(contains(e, "fingerprint mismatch")) << pos << ": " << e;
      }
    }
  }
  EXPECT_TRUE(contains(errorOf([&] { auto b = bytes; b[0] ^= 1; return b; }()), "bad magic"));
}

TEST(WeightsFile, TrailingBytesAreRefused) {
  auto bytes = edenet::random_weights::randomWeightsBytes(fileArch(), 4);
  bytes.push_back(0);
  EXPECT_TRUE(contains(errorOf(bytes), "trailing")) << errorOf(bytes);
}

TEST(WeightsFile, WrongVersionIsRefused) {
  const auto a = fileArch();
  const std::string e = errorOf(edenet::random_weights::encodeWeights(a, edenet::random_weights::randomTensors(a, 5), 2));
  EXPECT_TRUE(contains(e, "format version 2") && contains(e, "supports 1")) << e;
}

TEST(WeightsFile, TensorShapeDisagreeingWithArchIsRefused) {
  const auto a = fileArch();
  auto tensors = edenet::random_weights::randomTensors(a, 6);
  for (auto& [name, t] : tensors) {
    if (name == "bank0.mix") {
      t.shape = {16, 5};
      t.data.resize(80);
    }
  }
  const std::string e = errorOf(edenet::random_weights::encodeWeights(a, tensors));
  EXPECT_TRUE(contains(e, "'bank0.mix' has shape [ 16 5 ]") && contains(e, "[ 16 4 ]")) << e;
}

// Finite but absurd weights (a corrupted file with a recomputed fingerprint, a diverged
// training) were accepted and gave degenerate descriptors (~1e-36): refused by name.
TEST(WeightsFile, AbsurdWeightValuesAreRefused) {
  const auto a = fileArch();
  auto largest = [](edenet::random_weights::NamedTensors& t) {
    return std::max_element(t.begin(), t.end(), [](const auto& x, const auto& y) {
      return x.second.data.size() < y.second.data.size();
    });
  };
  for (const float absurd : {3e38f, -3e38f, 2e4f}) {
    auto tensors = edenet::random_weights::randomTensors(a, 7);
    const auto t = largest(tensors);
    t->second.data[3] = absurd;
    const std::string e = errorOf(edenet::random_weights::encodeWeights(a, tensors));
    EXPECT_TRUE(contains(e, "tensor '" + t->first + "'") && contains(e, "outside +-")) << absurd << ": " << e;
  }
  auto tensors = edenet::random_weights::randomTensors(a, 7);
  largest(tensors)->second.data[3] = 9e3f;  // large but possible
  EXPECT_EQ(errorOf(edenet::random_weights::encodeWeights(a, tensors)), "");
}

// The header rebuilt by `edit` (a string replacement, or any text): the rest of the file
// as it was, so the header's own faults are what the reader meets first.
std::vector<std::uint8_t> withHeader(const std::vector<std::uint8_t>& bytes,
                                     const std::function<std::string(std::string)>& edit) {
  const std::size_t len = bytes[12] | (bytes[13] << 8) | (bytes[14] << 16) | (bytes[15] << 24);
  const std::string header = edit(std::string(bytes.begin() + 16, bytes.begin() + 16 + len));
  std::vector<std::uint8_t> out(bytes.begin(), bytes.begin() + 12);
  edenet::random_weights::putU32(out, static_cast<std::uint32_t>(header.size()));
  out.insert(out.end(), header.begin(), header.end());
  out.insert(out.end(), bytes.begin() + 16 + len, bytes.end());
  return out;
}

std::function<std::string(std::string)> replace(const std::string& from, const std::string& to) {
  return [from, to](std::string h) {
    const std::size_t at = h.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? h : h.replace(at, from.size(), to);
  };
}

// Malformed JSON, a duplicate key, wrong types and missing keys: one error naming the file
// and the field (the header is parsed by nlohmann-json; nothing is used before it is checked).
TEST(WeightsFile, HeaderFaultsNameTheFileAndTheField) {
  const auto bytes = edenet::random_weights::randomWeightsBytes(fileArch(), 3);
  const std::string file = std::string(kName) + ": ";
  const std::pair<std::function<std::string(std::string)>, std::string> cases[] = {
      {replace("\"channels\": 11", "\"channels\": tru"), "corrupted header: [json.exception.parse_error.101]"},
      {replace("{\"format\"", "{\"arch\": 1, \"format\""), "corrupted header: duplicate key 'arch'"},
      {[](std::string) { return std::string(100, '[') + std::string(100, ']'); }, "nesting deeper than 64"},
      {[](std::string h) { return h + " x"; }, "corrupted header: [json.exception.parse_error.101]"},
      {[](std::string) { return std::string("[1, 2]"); }, "corrupted header: not a JSON object"},
      {replace("\"channels\": 11", "\"channels\": \"11\""), "header: 'channels' must be an integer"},
      {replace("\"channels\": 11", "\"channels\": 11.5"), "header: 'channels' must be an integer"},
      {replace("\"daa\": true", "\"daa\": 1"), "header: 'daa' must be true or false"},
      {replace("\"gain_max\": 100.0", "\"gain_max\": null"), "header: 'gain_max' must be a number"},
      {replace("\"filter\": \"gabor\"", "\"filter\": [\"gabor\"]"), "header: 'filter' must be a string"},
      {replace(", \"descriptor_dim\": 8", ""), "header: arch lacks key 'descriptor_dim'"},
      {replace("\"channels\": 11", "\"channels\": 11, \"colour\": 1"), "header: unknown key 'colour' in arch"},
      {replace("\"kernel_sizes\": [15, 9, 5]", "\"kernel_sizes\": {\"a\": 15}"), "header: 'kernel_sizes' must be an array"},
  };
  for (const auto& [edit, expected] : cases) {
    const std::string e = errorOf(withHeader(bytes, edit));
    EXPECT_EQ(e.rfind(file, 0), 0u) << e;
    EXPECT_TRUE(contains(e, expected)) << expected << ": " << e;
  }
  EXPECT_EQ(errorOf(withHeader(bytes, [](std::string h) { return h; })), "");
}

TEST(WeightsFile, MissingFileIsNamed) {
  try {
    edenet::readWeightsFile("/nonexistent/x.edenet");
    FAIL() << "no error";
  } catch (const edenet::WeightsFileError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/x.edenet: cannot open")) << e.what();
  }
}

TEST(WeightsFile, ReadFromDiskEqualsParse) {
  const auto bytes = edenet::random_weights::randomWeightsBytes(fileArch(), 7);
  const std::string path = ::testing::TempDir() + "edenet_fixture.bin";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  EXPECT_EQ(edenet::readWeightsFile(path).fingerprint, edenet::parseWeightsFile(kName, bytes).fingerprint);
  std::remove(path.c_str());
}

TEST(EngineRequest, MismatchesAreRefusedByName) {
  const auto w = edenet::parseWeightsFile(kName, edenet::random_weights::randomWeightsBytes(fileArch(), 8));
  auto refusal = [&](edenet::EngineRequest r) -> std::string {
    try {
      edenet::EdenetEngine engine(w, r);
    } catch (const edenet::WeightsFileError& e) {
      return e.what();
    }
    return "";
  };
  edenet::EngineRequest ok;
  ok.channels = 11; ok.depth_bins = 64; ok.length = 100;
  EXPECT_EQ(refusal(ok), "");
  auto r = ok; r.channels = 8;
  EXPECT_TRUE(contains(refusal(r), "channels (C) is 11 in the file, 8 requested")) << refusal(r);
  r = ok; r.depth_bins = 128;
  EXPECT_TRUE(contains(refusal(r), "depth_bins (D') is 64 in the file, 128 requested")) << refusal(r);
  r = ok; r.length = 50;
  EXPECT_TRUE(contains(refusal(r), "length (L) is 100")) << refusal(r);
  r = ok; r.filter = "conv";
  EXPECT_TRUE(contains(refusal(r), "filter is 'gabor'")) << refusal(r);
  r = ok; r.descriptor_dim = 256;
  EXPECT_TRUE(contains(refusal(r), "descriptor_dim is 8")) << refusal(r);
  edenet::PreprocessConfig pre = w.preprocess;
  r = ok; r.preprocess = &pre;
  EXPECT_EQ(refusal(r), "");
  pre.gain_max = 50.0;
  EXPECT_TRUE(contains(refusal(r), "preprocessing differs (gain_max: 100 in the file, 50 requested)")) << refusal(r);
  EXPECT_TRUE(contains(refusal(r), "scripts/weights_for_input.py")) << refusal(r);
}
