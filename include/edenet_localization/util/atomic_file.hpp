// Outputs that appear at their path complete or not at all, for every writer of the
// package (CSV and text, bags, map files, imported grid folders): the bytes go to a
// private temporary beside the target (same file system, so the final rename is atomic),
// which commit() flushes to disk and renames over the target. Destroyed without commit()
// (an exception, a failed check), the temporary is removed and the target untouched —
// never a half-written file for the next tool to misread.
#pragma once

#include <fstream>
#include <string>

namespace edenet {

class AtomicPath {
 public:
  enum class Kind { kFile, kDirectory };
  /// Creates the (empty) temporary: a file with ordinary permissions, or a folder.
  /// Throws std::runtime_error when it cannot be created.
  explicit AtomicPath(const std::string& target, Kind kind = Kind::kFile);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;

  const std::string& temporary() const { return tmp_; }
  const std::string& target() const { return target_; }
  /// Syncs a file's bytes to disk and renames the temporary over the target. Throws
  /// std::runtime_error naming the target.
  void commit();

 private:
  std::string target_, tmp_;
  Kind kind_;
  bool committed_ = false;
};

/// A text file written through an AtomicPath.
class AtomicTextFile {
 public:
  explicit AtomicTextFile(const std::string& path);
  std::ostream& stream() { return out_; }
  /// Flushes and renames into place. Throws std::runtime_error naming the path.
  void commit();

 private:
  AtomicPath path_;
  std::ofstream out_;  // after path_: closed before the temporary is removed
};

}  // namespace edenet
