#include "edenet_localization/core/channel_shift.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "edenet_localization/util/text.hpp"

namespace edenet {

void shiftChannels(const float* column, int channels, int depth_bins, int shift, float* out) {
  for (int c = 0; c < channels; ++c) {
    const int src = std::clamp(c - shift, 0, channels - 1);
    std::copy_n(column + static_cast<size_t>(src) * depth_bins, depth_bins, out + static_cast<size_t>(c) * depth_bins);
  }
}

std::vector<int> parseChannelShifts(const std::string& text, int max_abs) {
  std::vector<int> shifts;
  for (const std::string& token : listItems(text)) {
    double v = NAN;
    if (!parseWholeNumber(token, &v) || v != std::floor(v)) {
      throw std::invalid_argument("'" + token + "' is not a whole number of channels");
    }
    if (v == 0) throw std::invalid_argument("0 is the window as it is, always searched: list only shifts");
    if (std::fabs(v) > max_abs) {
      throw std::invalid_argument(token + " channels is beyond +-" + std::to_string(max_abs));
    }
    if (std::find(shifts.begin(), shifts.end(), static_cast<int>(v)) != shifts.end()) {
      throw std::invalid_argument(token + " is listed twice");
    }
    shifts.push_back(static_cast<int>(v));
  }
  return shifts;
}

}  // namespace edenet
