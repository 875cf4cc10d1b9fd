// Fuzz targets: one function per untrusted input, each taking arbitrary bytes.
//
// A target may only return (the input was read, or refused with the documented error
// type); a crash, a sanitizer report, another exception type or a hang is a finding.
// The same functions serve libFuzzer (`make fuzz`, one binary per target through
// libfuzzer_entry.cpp) and the corpus replay that `make test` runs (test_fuzz_corpus.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace edenet::fuzz {

using Target = int (*)(const uint8_t* data, size_t size);

int fuzzWeights(const uint8_t* data, size_t size);    // the EDENet weights file
int fuzzMap(const uint8_t* data, size_t size);        // the map file (HDF5)
int fuzzYaml(const uint8_t* data, size_t size);       // the flat yaml config + the localizer's keys
int fuzzSweep(const uint8_t* data, size_t size);      // a GprScan's fields through the scan core
int fuzzDt1(const uint8_t* data, size_t size);        // pulseEKKO .HD + .DT1
int fuzzDzt(const uint8_t* data, size_t size);        // GSSI .DZT
int fuzzMala(const uint8_t* data, size_t size);       // MALA .rad + .rd3
int fuzzCmu(const uint8_t* data, size_t size);        // CMU-GPR CSV folder
int fuzzNpy(const uint8_t* data, size_t size);        // GROUNDED .npy pair
int fuzzIpr(const uint8_t* data, size_t size);        // ImpulseRadar .iprh + .iprb

/// Every target by the name of its corpus folder (test/fuzz/corpus/<name>).
const std::vector<std::pair<std::string, Target>>& targets();

/// Splits an input into `n` parts (several files of one recording): each part but the
/// last is prefixed by its length as a little-endian uint32, clamped to what is left.
std::vector<std::string> splitInput(const uint8_t* data, size_t size, int n);

/// A private folder under /tmp for a target's files, removed at exit.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// Writes `bytes` to `name` in the folder; returns its path.
  std::string write(const std::string& name, const std::string& bytes) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace edenet::fuzz
