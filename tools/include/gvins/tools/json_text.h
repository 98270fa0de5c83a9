#pragma once
/// Writing JSON text by hand with a fixed number format, so that the same values always give the same bytes
/// (the Monte Carlo summary is compared byte for byte). Reading goes through yaml-cpp, which parses JSON
/// (YAML 1.2 is a superset), so the strict YAML helpers and their file:line errors apply.

#include <string>

namespace gvins::tools {

/// `text` as a JSON string literal: quoted, with ", \ and control characters escaped.
std::string jsonString(const std::string& text);

/// `value` printed with the printf `format` (default %.17g: read back to the same double), or null when it is
/// not finite (JSON has no NaN or infinity).
std::string jsonNumber(double value, const char* format = "%.17g");

}  // namespace gvins::tools
