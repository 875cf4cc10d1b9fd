// A driver message of the shape `Header header` + `float32[] trace` (e.g. the open Noggin
// driver's GPRTrace), read from its ROS 1 wire bytes without the driver's package: the
// definition the publisher sends says whether the bytes have that shape.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "edenet_localization/core/trace_layout.hpp"

namespace edenet {

struct HeaderTrace {
  uint32_t seq = 0;
  uint32_t stamp_sec = 0;
  uint32_t stamp_nsec = 0;
  std::string frame_id;
  std::vector<float> trace;
};

struct HeaderTraceShape {
  bool matches = false;
  bool extra_fields = false;  ///< more fields follow the trace (their bytes are skipped)
  std::string why;            ///< when it does not match: what the definition has instead
};

/// Checks that a message definition (the text of its .msg, as a connection header carries
/// it: its own fields, then a line of '=' before each dependency) starts with a Header and
/// a float32[] field. Comments, blank lines and constants are ignored.
HeaderTraceShape headerTraceShape(const std::string& definition);

/// Decodes the wire bytes of such a message: uint32 seq, uint32 sec, uint32 nsec, string
/// frame_id (uint32 length + bytes), uint32 count + count float32. Every length is checked
/// against `size`; bytes after the trace are a fault unless `extra_fields`. kMalformed
/// with the offending field on failure. Never throws.
TraceResult decodeHeaderTrace(const uint8_t* bytes, size_t size, bool extra_fields, HeaderTrace* out);

}  // namespace edenet
