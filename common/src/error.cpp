#include "gvins/common/error.h"

#include <cstdio>
#include <cstdlib>

namespace gvins {

namespace {
std::string formatLocation(const std::string& file, int line, const std::string& field, const std::string& message) {
  // Built with append() only: GCC 12 warns falsely (-Wrestrict) on operator+ chains here.
  std::string s = file;
  if (line > 0) s.append(":").append(std::to_string(line));
  s.append(": ");
  if (!field.empty()) s.append(field).append(": ");
  s.append(message);
  return s;
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& field, const std::string& message)
    : std::runtime_error(formatLocation(file, line, field, message)) {}

void assertionFailed(const char* expression, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "gvins: assertion failed: %s at %s:%d: %s\n", expression, file, line, message.c_str());
  std::abort();
}

}  // namespace gvins
