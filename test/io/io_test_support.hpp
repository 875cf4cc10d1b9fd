// Shared by the importer tests: where the real recordings are, temporary folders, and
// small file writers.
#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <fstream>
#include <string>
#include <vector>

#ifndef EDENET_REPO_ROOT
#error "EDENET_REPO_ROOT must be defined by cmake/importers.cmake"
#endif

namespace edenet::test {

/// ../shared/data/real beside the repository root, or "" when this clone has none.
inline std::string realDir() {
  const std::string dir = std::string(EDENET_REPO_ROOT) + "/../shared/data/real";
  struct stat st {};
  return stat((dir + "/README.md").c_str(), &st) == 0 ? dir : "";
}

/// Under CI=true the real files are part of the test environment: missing is a failure.
inline bool realFilesRequired() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// Skips the test when ../shared/data/real is absent (a user's clone), fails it under CI=true.
#define IOTEST_REQUIRE_REAL(dir)                                                                  \
  const std::string dir = edenet::test::realDir();                                                      \
  if (dir.empty() && edenet::test::realFilesRequired())                                                 \
    GTEST_FAIL() << "real GPR files not found at " EDENET_REPO_ROOT "/../shared/data/real, and CI=true" \
                    " requires them";                                                             \
  if (dir.empty()) GTEST_SKIP() << "real GPR files not found at " EDENET_REPO_ROOT                \
                                   "/../shared/data/real (a clone without shared/): skipped"

/// A fresh folder under /tmp, removed (with its files) when the object goes.
class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/edenet_io_test_XXXXXX";
    path_ = mkdtemp(name) ? name : "";
  }
  ~TempDir() {
    if (!path_.empty()) std::system(("rm -rf '" + path_ + "'").c_str());
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes, size_t count = SIZE_MAX) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(std::min(count, bytes.size())));
}

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
}

inline void copyFile(const std::string& from, const std::string& to) { writeBytes(to, readBytes(from)); }

template <typename T>
void put(std::vector<uint8_t>* bytes, size_t offset, T value) {
  if (bytes->size() < offset + sizeof(T)) bytes->resize(offset + sizeof(T));
  std::memcpy(bytes->data() + offset, &value, sizeof(T));
}

inline bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

}  // namespace edenet::test
