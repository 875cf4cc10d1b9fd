// The EDENet weights file (format version 1, written by scripts/edenet/weights_io.py;
// specification in docs/edenet.md): magic, version, a JSON header (architecture, input
// shape, preprocessing), float32 tensors, SHA-256 fingerprint. The reader checks every
// length against the file size, the fingerprint, and that the tensors are exactly the
// ones the architecture implies; any fault throws WeightsFileError naming file and fault.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/core/preprocess.hpp"
#include "edenet_localization/util/sha256.hpp"

namespace edenet {

constexpr std::uint32_t kWeightsFormatVersion = 1;
constexpr char kWeightsMagic[9] = "EDENETWT";
/// Largest |value| a tensor may hold. Trained EDENet parameters stay within a few units
/// (the shipped models: 2.3 at most); 1e4 leaves room for other recipes and refuses what
/// only corruption or a diverged training writes (3e38 overflows the first convolution).
constexpr float kMaxWeightMagnitude = 1e4f;

class WeightsFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Architecture hyper-parameters: the keys of scripts/edenet/config.py's EdenetConfig.
struct EdenetArch {
  int channels = 0, depth_bins = 0, length = 0;
  int pool_depth = 1, pool_time = 1, compressed_channels = 0;
  std::vector<int> kernel_sizes;
  int directions = 0;
  std::string filter;        ///< "gabor" | "conv"
  bool daa = true;
  int daa_reduction = 1;
  std::string daa_squeeze;   ///< "abs_mean" | "mean"
  int si_channels = 0, si_kernel1 = 1, si_kernel2 = 1, si_pool_depth = 1, si_pool_time = 1;
  int descriptor_dim = 0;

  int pooledDepth() const { return depth_bins / pool_depth; }
  int pooledLength() const { return length / pool_time; }
  int bankWidth(int bank) const { return pooledLength() - kernel_sizes[bank] + 1; }
  int siDepth() const { return pooledDepth() / si_pool_depth; }
  int siWidth(int bank) const { return bankWidth(bank) / si_pool_time; }
  int embeddingDim() const;
  /// Empty when consistent (same rules as EdenetConfig.validate()), else the fault.
  std::string validate() const;
};

struct Tensor {
  std::vector<int> shape;
  std::vector<float> data;
};

struct WeightsFile {
  std::string path;
  std::uint32_t version = 0;
  EdenetArch arch;
  PreprocessConfig preprocess;
  std::map<std::string, Tensor> tensors;
  Sha256Digest fingerprint{};
  std::string header_json;

  /// The named tensor; throws WeightsFileError if absent.
  const Tensor& tensor(const std::string& name) const;
};

/// Throws WeightsFileError unless `spacing_m` is the along-track window spacing the weights
/// were trained with (header meta.window_spacing_m; a file that does not say accepts any):
/// windows of another spacing describe other ground per window. The map builder and the
/// localizer both call it, so both refuse with the same message.
void checkTrainedSpacing(const WeightsFile& weights, double spacing_m);

/// The tensors (name -> shape) that `arch` needs, in file order.
std::vector<std::pair<std::string, std::vector<int>>> expectedTensors(const EdenetArch& arch);

/// Reads and verifies a weights file.
WeightsFile readWeightsFile(const std::string& path);
/// Same, from bytes already in memory; `path` only names the source in messages.
WeightsFile parseWeightsFile(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace edenet
