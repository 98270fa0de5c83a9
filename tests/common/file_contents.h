#pragma once
// Reading files back in tests: the bytes of one file, the names in one folder. One copy, so every test that
// compares outputs reads them the same way (binary: a CRLF stays a CRLF).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace gvins::test {

/// The whole file, byte for byte. A file that cannot be opened is a test failure (two missing files must not
/// compare equal as two empty strings) and gives "".
inline std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ADD_FAILURE() << "cannot open " << path.string();
    return {};
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The names of the entries directly in `dir`, sorted.
inline std::set<std::string> fileNamesIn(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(dir))
    names.insert(e.path().filename().string());
  return names;
}

}  // namespace gvins::test
