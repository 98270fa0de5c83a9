#pragma once
// Scratch folders for tests. ctest runs every test case as its own process, two or more at a time, and a CI run
// may share /tmp with a developer's build: a fixed name under TempDir() lets one test truncate a file another is
// reading (it did: EvalHostileInput failed once that way). The process id makes each folder private.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace gvins::test {

/// TempDir()/gvins_<name>_<pid>, not created and not emptied.
inline std::string scratchPath(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / ("gvins_" + name + "_" + std::to_string(::getpid())))
      .string();
}

/// scratchPath(name) with nothing there (removed if an earlier run left it): for a program that creates it.
inline std::string clearedScratchPath(const std::string& name) {
  const std::string dir = scratchPath(name);
  std::filesystem::remove_all(dir);
  return dir;
}

/// An empty folder private to this test process.
inline std::string freshScratchDir(const std::string& name) {
  const std::string dir = scratchPath(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace gvins::test
