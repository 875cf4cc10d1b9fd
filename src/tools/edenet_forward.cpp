// edenet_forward: runs the C++ EDENet engine on float32 files, for parity checks against
// the PyTorch reference and for offline use.
//   edenet_forward WEIGHTS INPUT OUTPUT [--stream] [--dump PREFIX]   (edenet_forward --help)
// Full mode: INPUT is float32 LE [N][C][D'][L] model-input windows; OUTPUT [N][d].
// --stream:  INPUT is float32 LE [T][C][D'] raw columns pushed one by one (incremental
//            forward); OUTPUT holds the T - L + 1 descriptors [T-L+1][d].
// --dec-weight W (with --stream): the localizer's fused descriptor, EDENet's and DEC's
//            (descriptor_dec_weight; model/dec_curves.hpp), [T-L+1][d + DEC's].
// --dump PREFIX: also writes each bank's LGF output V and DAA output V~ for every
//            descriptor to PREFIX.lgf<b>.bin / PREFIX.daa<b>.bin (float32 [x][y][k]).
#include <iostream>
#include <string>

#include "edenet_localization/model/file_forward.hpp"
#include "edenet_localization/offline/tool_options.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  std::string weights_path, input_path, output_path, dump;
  bool stream = false;
  double dec_weight = 0.0;
  edenet::offline::ToolOptions options("edenet_forward", "WEIGHTS INPUT OUTPUT [--stream [--dec-weight W]] [--dump PREFIX]",
                                       "the C++ EDENet engine on float32 files (parity with PyTorch, offline use)");
  options.positional("WEIGHTS", &weights_path, "an .edenet weights file");
  options.positional("INPUT", &input_path, "float32 LE [N][C][D'][L] model-input windows ([T][C][D'] columns with --stream)");
  options.positional("OUTPUT", &output_path, "float32 LE descriptors [N][d] ([T-L+1][d] with --stream)");
  options.add()
      ("stream", po::bool_switch(&stream), "push INPUT's columns one by one (the incremental forward)")
      ("dump", po::value(&dump)->value_name("PREFIX"),
       "also write each bank's LGF output V and DAA output V~ per descriptor to PREFIX.lgf<b>.bin / PREFIX.daa<b>.bin")
      ("dec-weight", po::value(&dec_weight)->value_name("W"),
       "with --stream: fused descriptors, EDENet's and DEC's energy curves with DEC weight W in [0, 1) "
       "(the localizer's descriptor_dec_weight)");
  options.parse(argc, argv);
  try {
    edenet::forwardFile(weights_path, input_path, output_path, stream, dump, dec_weight);
  } catch (const std::exception& e) {
    std::cerr << "edenet_forward: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
