#include "gvins/tools/output_files.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "gvins/common/error.h"

namespace gvins::tools {

void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::string partial = path + kPartialSuffix;
  std::error_code ec;
  try {
    write(partial);
  } catch (...) {
    std::filesystem::remove(partial, ec);
    throw;
  }
  // rename(2) replaces the target in one step: readers see the old file or the whole new one.
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw InputError(path, 0, "", "cannot rename the finished output into place: " + ec.message());
  }
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&text](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw InputError(tmp, 0, "", "write error");
  });
}

StreamedOutputFile::StreamedOutputFile(const std::string& path)
    : path_(path), file_(std::fopen((path + kPartialSuffix).c_str(), "w")) {
  if (file_ == nullptr)
    throw InputError(path + kPartialSuffix, 0, "", std::string("cannot write: ") + std::strerror(errno));
}

StreamedOutputFile::~StreamedOutputFile() { discard(); }

void StreamedOutputFile::write(const std::string& text) {
  GVINS_ASSERT(file_ != nullptr, "write after commit or discard");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
    throw InputError(path_ + kPartialSuffix, 0, "", std::string("write error: ") + std::strerror(errno));
}

void StreamedOutputFile::commit() {
  GVINS_ASSERT(file_ != nullptr, "commit after commit or discard");
  const bool failed = std::ferror(file_) != 0;
  const int rc = std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  const std::string partial = path_ + kPartialSuffix;
  if (failed || rc != 0) {
    std::filesystem::remove(partial, ec);
    throw InputError(partial, 0, "", "write error");
  }
  // rename(2) replaces the target in one step: readers see no file or the whole one.
  std::filesystem::rename(partial, path_, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw InputError(path_, 0, "", "cannot rename the finished output into place: " + ec.message());
  }
}

void StreamedOutputFile::discard() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(path_ + kPartialSuffix, ec);
}

void clearOutputFiles(const std::string& dir, const std::vector<std::string>& names) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "", "cannot create the output folder: " + ec.message());
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir, 0, "", "the output path is not a folder");
  for (const std::string& name : names) {
    for (const std::string& file : {dir + "/" + name, dir + "/" + name + kPartialSuffix}) {
      std::filesystem::remove(file, ec);
      if (ec) throw InputError(file, 0, "", "cannot remove the previous run's output: " + ec.message());
    }
  }
}

}  // namespace gvins::tools
