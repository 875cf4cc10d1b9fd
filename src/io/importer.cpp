#include "edenet_localization/io/importer.hpp"

#include <stdexcept>
#include <sys/stat.h>

#include "edenet_localization/io/cmu.hpp"
#include "edenet_localization/io/dt1.hpp"
#include "edenet_localization/io/dzt.hpp"
#include "edenet_localization/io/grounded.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/ipr.hpp"
#include "edenet_localization/io/mala.hpp"

namespace edenet::io {

Format parseFormat(const std::string& name) {
  if (name == "dzt") return Format::kDzt;
  if (name == "dt1") return Format::kDt1;
  if (name == "rd3" || name == "rd7" || name == "mala") return Format::kMala;
  if (name == "cmu") return Format::kCmu;
  if (name == "grounded") return Format::kGrounded;
  if (name == "ipr") return Format::kIpr;
  throw std::invalid_argument("unknown format '" + name + "' (dzt, dt1, rd3, rd7, cmu, grounded, ipr)");
}

const char* formatName(Format format) {
  switch (format) {
    case Format::kDzt: return "dzt";
    case Format::kDt1: return "dt1";
    case Format::kMala: return "rd3";
    case Format::kCmu: return "cmu";
    case Format::kGrounded: return "grounded";
    case Format::kIpr: return "ipr";
  }
  return "unknown";
}

Format detectFormat(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return Format::kCmu;
  const std::string ext = upperExtension(path);
  if (ext == "DZT") return Format::kDzt;
  if (ext == "DT1") return Format::kDt1;
  if (ext == "RD3" || ext == "RD7") return Format::kMala;
  if (ext == "NPY") return Format::kGrounded;
  if (ext == "CSV") return Format::kCmu;
  if (ext == "IPRH" || ext == "IPRB") return Format::kIpr;
  throw ImportError(path, "extension", "'" + ext + "' does not say the format: give --format");
}

GprRecording importRecording(Format format, const std::string& path, const ImportOptions& options) {
  // An option the format would ignore is refused rather than silently dropped.
  if (options.channel >= 0 && format != Format::kIpr)
    throw ImportError(path, "--channel", "selects an ImpulseRadar channel file pair; not used by this format");
  switch (format) {
    case Format::kDzt: return readDzt(path, options);
    case Format::kDt1: return readDt1(path, options);
    case Format::kMala: return readMala(path, options);
    case Format::kCmu: return readCmu(path, options);
    case Format::kGrounded: return readGrounded(path, options);
    case Format::kIpr: return readIpr(path, options);
  }
  throw ImportError(path, "format", "unknown");
}

}  // namespace edenet::io
