// A text file that appears at its path complete or not at all: written to a temporary
// file beside the target, flushed to disk and renamed over it by commit(). Destroyed
// without commit() (an exception, a crash), it removes the temporary and leaves the
// target untouched — never a half-written CSV for the next tool to misread.
#pragma once

#include <fstream>
#include <string>

namespace edenet {

class AtomicTextFile {
 public:
  /// Throws std::runtime_error when the temporary cannot be created.
  explicit AtomicTextFile(const std::string& path);
  ~AtomicTextFile();
  AtomicTextFile(const AtomicTextFile&) = delete;
  AtomicTextFile& operator=(const AtomicTextFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flushes, fsyncs and renames into place. Throws std::runtime_error naming the path.
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace edenet
