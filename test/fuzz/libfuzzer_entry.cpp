// libFuzzer's entry point for one target, chosen at compile time (EDENET_FUZZ_ENTRY).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return EDENET_FUZZ_ENTRY(data, size); }
