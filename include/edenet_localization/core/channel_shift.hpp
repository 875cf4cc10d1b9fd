// One preprocessed column moved across the array's channels by a whole number of channels.
// A revisit driven a little to the side of the map's lane sees in channel c what the map saw
// in a neighbouring channel (the grounded array: 0.15 m per channel). The localizer can
// describe each window also as if the vehicle sat that many channels over
// (search_channel_shifts) and keep the closest match, as it does for depth shifts.
#pragma once

#include <string>
#include <vector>

namespace edenet {

/// out[c][d] = column[c - shift][d], the nearest edge channel beyond either end
/// (channel-major C x D', as RollingWindow stores a column). `out` must not alias `column`.
void shiftChannels(const float* column, int channels, int depth_bins, int shift, float* out);

/// Parses a list of channel shifts ("1 -1": spaces or commas between them; "" = none).
/// Throws std::invalid_argument naming the fault: not a whole number, 0 (the unshifted view
/// is always searched), beyond +-max_abs, or a repeated value.
std::vector<int> parseChannelShifts(const std::string& text, int max_abs);

}  // namespace edenet
