#pragma once
/// @file
/// JSON text for what the project writes as JSON (glTF files, the web page's demo descriptions).

#include <string>
#include <string_view>

namespace qv::json {

/// s as a JSON string literal: quotes and backslashes escaped, control characters as \n, \t or
/// \u00XX; other bytes (UTF-8) as they are.
std::string quoted(std::string_view s);

/// v in the shortest digits that read back as it; 0 for ±0 (no "-0"), null where v is not
/// finite (JSON has no NaN or infinity).
std::string number(double v);

}  // namespace qv::json
