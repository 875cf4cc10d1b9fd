// Targets over the package's own files: weights, map and yaml config.
#include <string>

#include "edenet_localization/core/flat_yaml.hpp"
#include "edenet_localization/localize/localizer_config.hpp"
#include "edenet_localization/map/map_file.hpp"
#include "edenet_localization/model/weights_file.hpp"
#include "fuzz_targets.hpp"

namespace edenet::fuzz {

int fuzzWeights(const uint8_t* data, size_t size) {
  try {
    edenet::parseWeightsFile("fuzz.edenet", std::vector<std::uint8_t>(data, data + size));
  } catch (const edenet::WeightsFileError&) {
  }
  return 0;
}

int fuzzMap(const uint8_t* data, size_t size) {
  static const ScratchDir dir;
  const std::string path = dir.write("map.h5", std::string(reinterpret_cast<const char*>(data), size));
  edenet::MapExpectations expect;
  expect.load_index = true;  // the stored FLANN index too
  try {
    edenet::readMapFile(path, expect);
  } catch (const edenet::MapFileError&) {
  }
  return 0;
}

int fuzzYaml(const uint8_t* data, size_t size) {
  try {
    const edenet::FlatYaml yaml = edenet::FlatYaml::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    edenet::ParamReader p(yaml);
    edenet::readLocalizerConfig(p);
    p.rejectUnknownKeys();
  } catch (const edenet::ConfigError&) {
  }
  return 0;
}

}  // namespace edenet::fuzz
