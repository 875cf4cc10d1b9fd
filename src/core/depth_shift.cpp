#include "edenet_localization/core/depth_shift.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "edenet_localization/util/text.hpp"

namespace edenet {

void shiftDepth(const float* column, int channels, int depth_bins, double shift_bins, float* out) {
  for (int d = 0; d < depth_bins; ++d) {
    const double src = std::clamp(d - shift_bins, 0.0, static_cast<double>(depth_bins - 1));
    const int lo = static_cast<int>(std::floor(src));
    const int hi = std::min(lo + 1, depth_bins - 1);
    const float frac = static_cast<float>(src - lo);
    for (int c = 0; c < channels; ++c) {
      const float* in = column + static_cast<size_t>(c) * depth_bins;
      out[static_cast<size_t>(c) * depth_bins + d] = (1.0f - frac) * in[lo] + frac * in[hi];
    }
  }
}

std::vector<double> parseDepthShifts(const std::string& text, double max_abs_ns) {
  std::vector<double> shifts;
  for (const std::string& token : listItems(text)) {
    double v = NAN;
    if (!parseWholeNumber(token, &v)) throw std::invalid_argument("'" + token + "' is not a number");
    if (!std::isfinite(v)) throw std::invalid_argument("'" + token + "' is not finite");
    if (std::fabs(v) > max_abs_ns) {
      std::ostringstream why;
      why << token << " ns is beyond +-" << max_abs_ns << " ns (a quarter of the crop)";
      throw std::invalid_argument(why.str());
    }
    if (std::find(shifts.begin(), shifts.end(), v) != shifts.end()) {
      throw std::invalid_argument(token + " ns is listed twice");
    }
    shifts.push_back(v);
  }
  if (shifts.empty()) throw std::invalid_argument("no shift: list at least one (0 = the window as it is)");
  return shifts;
}

}  // namespace edenet
