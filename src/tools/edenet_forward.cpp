// edenet_forward: runs the C++ EDENet engine on float32 files, for parity checks against
// the PyTorch reference and for offline use.
//   edenet_forward WEIGHTS INPUT OUTPUT [--stream] [--dump PREFIX]   (edenet_forward --help)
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
#include "edenet_localization/offline/tool_options.hpp"

namespace {

namespace po = boost::program_options;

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
  std::string weights_path, input_path, output_path, dump;
  bool stream = false;
  edenet::offline::ToolOptions options("edenet_forward", "WEIGHTS INPUT OUTPUT [--stream] [--dump PREFIX]",
                                       "the C++ EDENet engine on float32 files (parity with PyTorch, offline use)");
  options.positional("WEIGHTS", &weights_path, "an .edenet weights file");
  options.positional("INPUT", &input_path, "float32 LE [N][C][D'][L] model-input windows ([T][C][D'] columns with --stream)");
  options.positional("OUTPUT", &output_path, "float32 LE descriptors [N][d] ([T-L+1][d] with --stream)");
  options.add()
      ("stream", po::bool_switch(&stream), "push INPUT's columns one by one (the incremental forward)")
      ("dump", po::value(&dump)->value_name("PREFIX"),
       "also write each bank's LGF output V and DAA output V~ per descriptor to PREFIX.lgf<b>.bin / PREFIX.daa<b>.bin");
  options.parse(argc, argv);
  try {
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
    if (!out) throw std::runtime_error(output_path + ": write failed");
  } catch (const std::exception& e) {
    std::cerr << "edenet_forward: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
