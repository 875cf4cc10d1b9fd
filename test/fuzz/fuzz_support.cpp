#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fuzz_targets.hpp"

namespace edenet::fuzz {

const std::vector<std::pair<std::string, Target>>& targets() {
  static const std::vector<std::pair<std::string, Target>> all = {
      {"weights", fuzzWeights}, {"map", fuzzMap}, {"yaml", fuzzYaml}, {"sweep", fuzzSweep}, {"dt1", fuzzDt1},
      {"dzt", fuzzDzt},         {"mala", fuzzMala}, {"cmu", fuzzCmu}, {"npy", fuzzNpy},
      {"ipr", fuzzIpr}};
  return all;
}

std::vector<std::string> splitInput(const uint8_t* data, size_t size, int n) {
  std::vector<std::string> parts;
  size_t at = 0;
  for (int k = 0; k + 1 < n; ++k) {
    uint32_t len = 0;
    if (size - at >= 4) {
      std::memcpy(&len, data + at, 4);  // little-endian hosts only (x86_64, aarch64)
      at += 4;
    } else {
      at = size;
    }
    len = static_cast<uint32_t>(std::min<size_t>(len, size - at));
    parts.emplace_back(reinterpret_cast<const char*>(data + at), len);
    at += len;
  }
  parts.emplace_back(reinterpret_cast<const char*>(data + at), size - at);
  return parts;
}

ScratchDir::ScratchDir() {
  char tmpl[] = "/tmp/edenet_fuzz_XXXXXX";
  if (mkdtemp(tmpl) == nullptr) throw std::runtime_error("cannot create a scratch folder under /tmp");
  path_ = tmpl;
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string ScratchDir::write(const std::string& name, const std::string& bytes) const {
  const std::string file = path_ + "/" + name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file);
  return file;
}

}  // namespace edenet::fuzz
