#include "edenet_localization/io/options.hpp"

#include <cctype>
#include <fstream>

namespace edenet::io {

namespace {
size_t extensionDot(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string::npos;
  return dot;
}
}  // namespace

std::string findSidecar(const std::string& path, std::initializer_list<const char*> extensions) {
  const size_t dot = extensionDot(path);
  const std::string stem = dot == std::string::npos ? path : path.substr(0, dot);
  for (const char* ext : extensions) {
    const std::string candidate = stem + ext;
    if (std::ifstream(candidate).good()) return candidate;
  }
  return "";
}

std::string upperExtension(const std::string& path) {
  const size_t dot = extensionDot(path);
  if (dot == std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return ext;
}

}  // namespace edenet::io
