// Targets over the vendor formats import_gpr reads. Multi-file recordings come from one
// input split into its files (splitInput); a reader may only return a recording or throw
// ImportError naming the file and field.
#include <initializer_list>
#include <string>

#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/importer.hpp"
#include "fuzz_targets.hpp"

namespace edenet::fuzz {
namespace {

using edenet::io::Format;

// Writes the parts under `names` (the first is the file the reader is given) and reads it.
int readParts(Format format, const uint8_t* data, size_t size, std::initializer_list<const char*> names,
              const edenet::io::ImportOptions& options = {}, const char* open = nullptr) {
  static const ScratchDir dir;
  const std::vector<std::string> parts = splitInput(data, size, static_cast<int>(names.size()));
  std::string first;
  size_t k = 0;
  for (const char* name : names) {
    const std::string path = dir.write(name, parts[k++]);
    if (first.empty()) first = path;
  }
  try {
    edenet::io::importRecording(format, open ? dir.path() + "/" + open : first, options);
  } catch (const edenet::io::ImportError&) {
  }
  return 0;
}

}  // namespace

int fuzzDt1(const uint8_t* data, size_t size) { return readParts(Format::kDt1, data, size, {"LINE.DT1", "LINE.HD"}); }

int fuzzDzt(const uint8_t* data, size_t size) { return readParts(Format::kDzt, data, size, {"FILE.DZT", "FILE.DZG"}); }

int fuzzMala(const uint8_t* data, size_t size) {
  return readParts(Format::kMala, data, size, {"line.rd3", "line.rad", "line.cor"});
}

int fuzzCmu(const uint8_t* data, size_t size) {
  edenet::io::ImportOptions options;
  options.sample_interval_ns = 0.25;  // the format has none
  return readParts(Format::kCmu, data, size, {"gpr_meas.csv", "ts_meas.csv", "we_odom.csv"}, options, "");
}

int fuzzNpy(const uint8_t* data, size_t size) {
  edenet::io::ImportOptions options;
  options.sample_interval_ns = 0.1;  // GROUNDED arrays hold none
  return readParts(Format::kGrounded, data, size, {"run.npy", "run_UTM_point.npy"}, options);
}

int fuzzIpr(const uint8_t* data, size_t size) {
  return readParts(Format::kIpr, data, size, {"line_0.iprh", "line_0.iprb"});
}

}  // namespace edenet::fuzz
