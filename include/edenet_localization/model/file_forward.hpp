// The C++ EDENet engine over float32 files (edenet_forward): the parity checks against the
// PyTorch reference and offline use.
#pragma once

#include <string>

namespace edenet {

/// Full mode: `input` holds float32 LE [N][C][D'][L] model-input windows, `output` gets
/// [N][d]. `stream`: `input` holds [T][C][D'] raw columns pushed one by one (incremental
/// forward), `output` the T - L + 1 descriptors. `dump` (a prefix, empty: none): each
/// bank's LGF output V and DAA output V~ per descriptor to <dump>.lgf<b>.bin / .daa<b>.bin.
/// `dec_weight` > 0 (stream only): the localizer's fused descriptors, [T-L+1][d + DEC's]
/// (model/dec_curves.hpp). Throws std::runtime_error naming the file and the fault.
void forwardFile(const std::string& weights_path, const std::string& input_path, const std::string& output_path,
                 bool stream, const std::string& dump, double dec_weight = 0.0);

}  // namespace edenet
