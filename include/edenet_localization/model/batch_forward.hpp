// Many windows through EDENet at once (map building, evaluation), on a configurable
// number of threads: each thread runs its own copy of the engine (engines hold scratch
// buffers), windows are split into contiguous ranges, so the result equals the
// single-threaded forward exactly. One thread by default, like everything on the
// localizer's hot path.
#pragma once

#include <cstddef>

#include "edenet_localization/model/edenet.hpp"

namespace edenet {

/// `windows`: n windows of C * D' * L floats each; `descriptors`: n * d floats out.
void forwardBatch(const EdenetEngine& engine, const float* windows, std::size_t n, float* descriptors,
                  int threads = 1);

}  // namespace edenet
