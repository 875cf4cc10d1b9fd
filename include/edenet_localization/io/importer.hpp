// One entry point for every format: name or detect the format, read the recording.
#pragma once

#include <string>

#include "edenet_localization/io/options.hpp"
#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

enum class Format { kDzt, kDt1, kMala, kCmu, kGrounded, kIpr };

/// "dzt", "dt1", "rd3" (also "rd7", "mala"), "cmu", "grounded", "ipr"; throws
/// std::invalid_argument listing the names otherwise.
Format parseFormat(const std::string& name);
const char* formatName(Format format);

/// From the extension: .dzt, .dt1, .rd3/.rd7, .npy (grounded), .csv or a folder (cmu),
/// .iprh/.iprb (ipr).
/// Throws ImportError when the extension says nothing.
Format detectFormat(const std::string& path);

GprRecording importRecording(Format format, const std::string& path, const ImportOptions& options);

}  // namespace edenet::io
