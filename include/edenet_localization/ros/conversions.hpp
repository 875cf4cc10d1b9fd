// GprScan message <-> core Sweep.
#pragma once

#include <string>

#include "edenet_localization/GprScan.h"
#include "edenet_localization/core/sweep.hpp"

namespace edenet_ros {

/// Fills `out` from `msg`, reusing out's buffer (no allocation once sized). Sizes that
/// do not fit an int become -1 so that validateSweep() rejects them by name.
void fromMsg(const edenet_localization::GprScan& msg, edenet::Sweep* out);

/// A new message holding `sweep`, stamped with sweep.stamp.
edenet_localization::GprScanPtr toMsg(const edenet::Sweep& sweep, const std::string& frame_id);

}  // namespace edenet_ros
