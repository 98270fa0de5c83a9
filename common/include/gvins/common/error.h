#pragma once
/// Errors. Bad input, bad configuration and I/O failures throw InputError with a message a user can act on
/// (naming file, line and field); tools/ catch it and exit with code 2. Broken invariants (bugs) use
/// GVINS_ASSERT, which names the expression, file and line and aborts.

#include <stdexcept>
#include <string>

namespace gvins {

/// A problem with user input: a data file, a configuration or a command line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  /// "file:line: field: message" (line 0 or an empty field are left out).
  InputError(const std::string& file, int line, const std::string& field, const std::string& message);
};

[[noreturn]] void assertionFailed(const char* expression, const char* file, int line, const std::string& message);

}  // namespace gvins

/// Checks an invariant in every build type; on failure prints expression, file, line and the message, aborts.
#define GVINS_ASSERT(expr, message)                                          \
  do {                                                                       \
    if (!(expr)) ::gvins::assertionFailed(#expr, __FILE__, __LINE__, (message)); \
  } while (false)
