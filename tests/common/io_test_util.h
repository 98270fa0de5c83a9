#pragma once
// Helpers of the dataset I/O tests: fresh temporary folders, text files, and checks of InputError messages.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include "gvins/common/error.h"
#include "file_contents.h"
#include "scratch_dir.h"

namespace gvins::test {

/// An empty folder unique to this test process and name.
inline std::string freshDir(const std::string& name) { return freshScratchDir("io_" + name); }

/// Writes `content` verbatim (binary, so CRLF stays CRLF) to dir/name and returns the path.
inline std::string writeText(const std::string& dir, const std::string& name, const std::string& content) {
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

/// Message of the InputError thrown by f, or "<no error>" (so that substring checks fail visibly).
inline std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

/// Checks that f throws InputError whose message contains every part.
inline void expectInputError(const std::function<void()>& f, std::initializer_list<const char*> parts) {
  const std::string msg = inputErrorOf(f);
  for (const char* part : parts) {
    EXPECT_NE(msg.find(part), std::string::npos) << "message '" << msg << "' lacks '" << part << "'";
  }
}

/// A malformed file and what its InputError must name: location ("file:line:"), field and a part of the text.
struct BadFileCase {
  const char* content;
  const char* location;
  const char* field;
  const char* text;
};

/// Writes each case's content to dir/name and checks that read(path) throws the InputError the case describes.
inline void expectBadFilesRejected(const std::string& dir, const std::string& name,
                                   const std::function<void(const std::string&)>& read,
                                   std::initializer_list<BadFileCase> cases) {
  for (const BadFileCase& c : cases) {
    SCOPED_TRACE(c.content);
    const std::string path = writeText(dir, name, c.content);
    expectInputError([&] { read(path); }, {c.location, c.field, c.text});
  }
}

/// A malformed record line and what its InputError must name (field, a part of the text).
struct BadLineCase {
  const char* line;
  const char* field;
  const char* text;
};

/// Writes `head` followed by each case's line to dir/name and checks that read(path) throws an InputError naming
/// `location` (the bad line's "file:line:"), the case's field and text.
inline void expectBadLinesRejected(const std::string& dir, const std::string& name, const std::string& head,
                                   const char* location, const std::function<void(const std::string&)>& read,
                                   std::initializer_list<BadLineCase> cases) {
  for (const BadLineCase& c : cases) {
    SCOPED_TRACE(c.line);
    const std::string path = writeText(dir, name, head + c.line + "\n");
    expectInputError([&] { read(path); }, {location, c.field, c.text});
  }
}

}  // namespace gvins::test
