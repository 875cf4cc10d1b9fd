// edenet_forward: runs the C++ EDENet engine on float32 files, for parity checks against
// the PyTorch reference and for offline use.
//   edenet_forward WEIGHTS INPUT OUTPUT [--stream] [--dump PREFIX]
// Full mode: INPUT is float32 LE [N][C][D'][L] model-input windows; OUTPUT [N][d].
// --stream:  INPUT is float32 LE [T][C][D'] raw columns pushed one by one (incremental
//            forward); OUTPUT holds the T - L + 1 descriptors [T-L+1][d].
// --dump PREFIX: also writes each bank's LGF output V and DAA output V~ for every
//            descriptor to PREFIX.lgf<b>.bin / PREFIX.daa<b>.bin (float32 [x][y][k]).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "edenet_localization/model/edenet.hpp"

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

int main(int argc, char** argv) {
  std::vector<std::string> pos;
  bool stream = false;
  std::string dump;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--stream") stream = true;
    else if (arg == "--dump" && i + 1 < argc) dump = argv[++i];
    else pos.push_back(arg);
  }
  if (pos.size() != 3) {
    std::cerr << "usage: edenet_forward WEIGHTS INPUT OUTPUT [--stream] [--dump PREFIX]\n";
    return 2;
  }
  try {
    const edenet::WeightsFile weights = edenet::readWeightsFile(pos[0]);
    const edenet::EdenetArch& a = weights.arch;
    edenet::EngineRequest request;
    request.channels = a.channels;
    request.depth_bins = a.depth_bins;
    request.length = a.length;
    edenet::EdenetEngine engine(weights, request);
    const std::vector<float> input = readFloats(pos[1]);
    const size_t unit = static_cast<size_t>(a.channels) * a.depth_bins * (stream ? 1 : a.length);
    if (input.empty() || input.size() % unit != 0)
      throw std::runtime_error(pos[1] + ": " + std::to_string(input.size()) +
                               " floats is not a whole number of " + std::to_string(unit) + "-float items");
    std::ofstream out(pos[2], std::ios::binary);
    if (!out) throw std::runtime_error(pos[2] + ": cannot create");
    std::vector<std::ofstream> dumps;
    for (size_t b = 0; !dump.empty() && b < a.kernel_sizes.size(); ++b) {
      dumps.emplace_back(dump + ".lgf" + std::to_string(b) + ".bin", std::ios::binary);
      dumps.emplace_back(dump + ".daa" + std::to_string(b) + ".bin", std::ios::binary);
    }
    std::vector<float> descriptor(engine.descriptorDim());
    for (size_t i = 0; i < input.size() / unit; ++i) {
      bool produced = true;
      if (stream) produced = engine.pushColumn(&input[i * unit], descriptor.data());
      else engine.forward(&input[i * unit], descriptor.data());
      if (!produced) continue;
      append(out, descriptor);
      for (size_t b = 0; b < dumps.size() / 2; ++b) {
        append(dumps[2 * b], engine.lgfOutput(static_cast<int>(b)));
        append(dumps[2 * b + 1], engine.daaOutput(static_cast<int>(b)));
      }
    }
    if (!out) throw std::runtime_error(pos[2] + ": write failed");
  } catch (const std::exception& e) {
    std::cerr << "edenet_forward: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
