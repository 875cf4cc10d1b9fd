#include "edenet_localization/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace edenet {

AtomicTextFile::AtomicTextFile(const std::string& path)
    : path_(path), tmp_(path + ".tmp-" + std::to_string(::getpid())) {
  out_.open(tmp_, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create " + tmp_ + " (beside " + path + ")");
}

AtomicTextFile::~AtomicTextFile() {
  if (committed_) return;
  out_.close();
  std::remove(tmp_.c_str());
}

void AtomicTextFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  const int fd = ::open(tmp_.c_str(), O_RDONLY);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!written || !synced || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error("cannot write " + path_ + " (disk full or not writable?)");
  }
  committed_ = true;
}

}  // namespace edenet
