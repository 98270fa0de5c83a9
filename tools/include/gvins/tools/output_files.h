#pragma once
/// Output files a user can trust (DESIGN §6: "written whole or not at all"): each file is written under a
/// temporary name beside its final one and renamed when complete, so a killed run never leaves a truncated
/// file under the final name; and a run clears the previous run's outputs from a reused folder when it
/// starts, so old and new files never mix.

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace gvins::tools {

/// Suffix of a file being written (renamed away when complete).
inline constexpr const char* kPartialSuffix = ".partial";

/// Calls `write(temporary_path)` to write the whole file, then renames it to `path`. If `write` throws, the
/// temporary file is removed and the exception passes on; `path` is then absent. Throws InputError when the
/// rename fails.
void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write);
/// Writes `text` to `path` whole or not at all (writeFileAtomically); InputError naming the file on a write error.
void writeTextFileAtomically(const std::string& path, const std::string& text);

/// A file written piece by piece under `path` + kPartialSuffix and renamed to `path` by commit(): for outputs that
/// grow with the run and must not be held in memory. Destroyed without commit() (an exception in flight), it
/// removes the partial file; `path` never holds a partial file either way.
class StreamedOutputFile {
 public:
  /// Opens the partial file (truncated). Throws InputError naming it.
  explicit StreamedOutputFile(const std::string& path);
  ~StreamedOutputFile();
  StreamedOutputFile(const StreamedOutputFile&) = delete;
  StreamedOutputFile& operator=(const StreamedOutputFile&) = delete;

  /// Appends `text`. Throws InputError on a write error.
  void write(const std::string& text);
  /// Closes the file and renames it to its final name. Throws InputError on a write or rename error (the partial
  /// file is then removed).
  void commit();
  /// Closes and removes the partial file (nothing under the final name).
  void discard();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

/// Creates `dir` and removes every file of `names` in it, and their partial files. Throws InputError naming
/// the folder or the file that could not be removed.
void clearOutputFiles(const std::string& dir, const std::vector<std::string>& names);

}  // namespace gvins::tools
