// The export the other way: a recording as a folder of .npy arrays plus meta.json, for
// users' own Python tools (layout in docs/importers.md).
#pragma once

#include <string>

#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

/// Writes `dir` (which must not exist yet) atomically: everything goes into a temporary
/// folder beside it that is renamed at the end, so a failure leaves nothing at `dir`.
///   data.npy       float32 [N, C, D]   (the GprScan layout, channel-major per sweep)
///   stamps.npy     float64 [N]         (seconds)
///   positions.npy  float64 [N, 5]      valid (0/1), x, y, z, yaw (NaN unknown); only with positions
///   meta.json      sizes, sample interval, channel spacing, position kind, crs, metadata
/// Throws std::runtime_error (mixed sweep shapes, existing target, I/O failure).
void writeArrayExport(const std::string& dir, const GprRecording& rec);

}  // namespace edenet::io
