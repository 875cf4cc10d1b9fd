#include "edenet_localization/model/file_forward.hpp"

#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <vector>

#include "edenet_localization/model/edenet.hpp"
#include "edenet_localization/model/place_describer.hpp"

namespace edenet {

namespace {

std::vector<float> readFloats(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() % 4 != 0) throw std::runtime_error(path + ": size is not a multiple of 4");
  std::vector<float> v(bytes.size() / 4);
  std::copy(bytes.begin(), bytes.end(), reinterpret_cast<char*>(v.data()));
  return v;
}

void append(std::ofstream& out, const std::vector<float>& v) {
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * 4));
}

}  // namespace

void forwardFile(const std::string& weights_path, const std::string& input_path, const std::string& output_path,
                 bool stream, const std::string& dump, double dec_weight) {
  DescriptorConfig fusion;
  fusion.dec_weight = dec_weight;
  const std::string bad = fusion.validate();
  if (!bad.empty()) throw std::runtime_error("--dec-weight: " + bad);
  if (fusion.fused() && (!stream || !dump.empty())) {
    throw std::runtime_error("--dec-weight needs --stream and no --dump (DEC is computed from raw columns)");
  }
  const edenet::WeightsFile weights = edenet::readWeightsFile(weights_path);
  const edenet::EdenetArch& a = weights.arch;
  edenet::EngineRequest request;
  request.channels = a.channels;
  request.depth_bins = a.depth_bins;
  request.length = a.length;
  edenet::EdenetEngine engine(weights, request);
  const std::vector<float> input = readFloats(input_path);
  const size_t unit = static_cast<size_t>(a.channels) * a.depth_bins * (stream ? 1 : a.length);
  if (input.empty() || input.size() % unit != 0)
    throw std::runtime_error(input_path + ": " + std::to_string(input.size()) +
                             " floats is not a whole number of " + std::to_string(unit) + "-float items");
  std::ofstream out(output_path, std::ios::binary);
  if (!out) throw std::runtime_error(output_path + ": cannot create");
  std::vector<std::ofstream> dumps;
  for (size_t b = 0; !dump.empty() && b < a.kernel_sizes.size(); ++b) {
    dumps.emplace_back(dump + ".lgf" + std::to_string(b) + ".bin", std::ios::binary);
    dumps.emplace_back(dump + ".daa" + std::to_string(b) + ".bin", std::ios::binary);
  }
  std::optional<PlaceDescriber> fused;  // the map builder's describer, when fusing
  if (fusion.fused()) fused.emplace(weights, request, fusion, std::vector<double>{0.0});
  std::vector<float> descriptor(fused ? fused->dim() : engine.descriptorDim());
  for (size_t i = 0; i < input.size() / unit; ++i) {
    bool produced = true;
    if (fused) produced = fused->pushColumn(&input[i * unit], descriptor.data());
    else if (stream) produced = engine.pushColumn(&input[i * unit], descriptor.data());
    else engine.forward(&input[i * unit], descriptor.data());
    if (!produced) continue;
    append(out, descriptor);
    for (size_t b = 0; b < dumps.size() / 2; ++b) {
      append(dumps[2 * b], engine.lgfOutput(static_cast<int>(b)));
      append(dumps[2 * b + 1], engine.daaOutput(static_cast<int>(b)));
    }
  }
  if (!out) throw std::runtime_error(output_path + ": write failed");
}

}  // namespace edenet
