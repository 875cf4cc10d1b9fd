// One preprocessed column moved along the depth axis by a (fractional) number of bins.
// Rain slows the top soil, so a revisit's deeper echoes arrive later than the map's;
// frost and snow move them earlier. The localizer describes each window also as if its
// echoes sat a little earlier or later (search_depth_shifts_ns) and keeps the closest
// match: the descriptor itself is not invariant to a shift of one or two bins.
#pragma once

#include <string>
#include <vector>

namespace edenet {

/// out[c][d] = column[c][d - shift_bins], linearly interpolated, the nearest edge value
/// beyond either end (channel-major C x D', as RollingWindow stores a column). A positive
/// shift moves the echoes later (deeper). `out` must not alias `column`.
void shiftDepth(const float* column, int channels, int depth_bins, double shift_bins, float* out);

/// Parses a list of shifts in ns ("0 -1 0.5": spaces or commas between them). Throws
/// std::invalid_argument naming the fault: not a number, not finite, beyond +-max_abs_ns,
/// a repeated value, or an empty list.
std::vector<double> parseDepthShifts(const std::string& text, double max_abs_ns);

}  // namespace edenet
