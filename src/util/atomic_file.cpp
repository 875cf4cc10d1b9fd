#include "edenet_localization/util/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace edenet {

AtomicPath::AtomicPath(const std::string& target, Kind kind) : target_(target), kind_(kind) {
  std::vector<char> name(target.begin(), target.end());
  const std::string suffix = ".tmp-XXXXXX";
  name.insert(name.end(), suffix.begin(), suffix.end());
  name.push_back('\0');
  if (kind == Kind::kDirectory) {
    if (!mkdtemp(name.data())) throw std::runtime_error("cannot create a temporary folder beside " + target);
  } else {
    const int fd = mkstemp(name.data());
    if (fd < 0) throw std::runtime_error("cannot create a temporary file beside " + target + " (is the folder writable?)");
    const mode_t mask = umask(0);  // mkstemp makes 0600; outputs are ordinary files
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    close(fd);
  }
  tmp_ = name.data();
}

AtomicPath::~AtomicPath() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(tmp_, ignored);
}

void AtomicPath::commit() {
  if (kind_ == Kind::kFile) {  // the rename is atomic only once the bytes are on disk
    const int fd = ::open(tmp_.c_str(), O_RDONLY);
    const bool synced = fd >= 0 && ::fsync(fd) == 0;
    if (fd >= 0) ::close(fd);
    if (!synced) throw std::runtime_error("cannot write " + target_ + " (disk full?)");
  }
  if (std::rename(tmp_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + tmp_ + " to " + target_ +
                             (kind_ == Kind::kDirectory ? " (does it exist already?)" : ""));
  }
  committed_ = true;
}

AtomicTextFile::AtomicTextFile(const std::string& path) : path_(path) {
  out_.open(path_.temporary(), std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create " + path_.temporary() + " (beside " + path + ")");
}

void AtomicTextFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written) throw std::runtime_error("cannot write " + path_.target() + " (disk full or not writable?)");
  path_.commit();
}

}  // namespace edenet
