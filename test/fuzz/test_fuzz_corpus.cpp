// Replays every fuzz target's committed corpus (test/fuzz/corpus/<target>/: the seeds,
// every crash found so far and the inputs libFuzzer kept as interesting). A target that
// crashes, reports under the sanitizers (make sanitize) or throws anything but its
// documented error fails here, in `make test`, without clang or libFuzzer.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz_targets.hpp"

namespace fs = std::filesystem;

namespace {

std::string corpusRoot() { return EDENET_FUZZ_CORPUS; }

}  // namespace

TEST(FuzzCorpus, EveryTargetHasACorpus) {
  for (const auto& [name, target] : edenet::fuzz::targets()) {
    const fs::path dir = fs::path(corpusRoot()) / name;
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    EXPECT_GT(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0) << dir;
  }
}

TEST(FuzzCorpus, EveryInputIsReadOrRefused) {
  for (const auto& [name, target] : edenet::fuzz::targets()) {
    std::vector<fs::path> inputs;
    for (const auto& e : fs::directory_iterator(fs::path(corpusRoot()) / name)) inputs.push_back(e.path());
    std::sort(inputs.begin(), inputs.end());
    for (const fs::path& input : inputs) {
      std::ifstream in(input, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      SCOPED_TRACE(input.string());
      try {
        EXPECT_EQ(target(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << ": " << input << " escaped with " << e.what();
      }
    }
  }
}
