#pragma once
/// \file atomic_file.h
/// \brief Outputs that appear whole or not at all: write to a temporary file beside the target, then rename.

#include <fstream>
#include <string>
#include <vector>

namespace spacecurve::io {

/// \brief Throws OutputError unless `path` can be written: its folder exists, it is not a folder, and it
/// is none of `inputs` (compared as files, so `./a.csv` equals `a.csv`).
void checkOutputPath(const std::string& path, const std::vector<std::string>& inputs);

/// \brief A file written to `.<name>.tmp-XXXXXX` in the target's folder and renamed over `path` by
/// `commit()`. If it is destroyed before `commit()`, the temporary file is removed and `path` untouched.
/// \code
///   spacecurve::io::AtomicFile out("poses.csv");
///   out.stream() << "index,segment,...\n";
///   out.commit();  // poses.csv appears, complete
/// \endcode
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return stream_; }
  /// Flushes, syncs to disk and closes the temporary file; throws OutputError if anything failed. Call it
  /// on every output before publishing any, so that a failure leaves none of them changed.
  void finish();
  /// Renames the finished file into place (finishing it first if needed); throws OutputError on failure.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream stream_;
  bool finished_ = false;
  bool committed_ = false;
};

}  // namespace spacecurve::io
