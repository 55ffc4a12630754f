#pragma once
// The message of the qv::Error a call throws, or "" when it throws none: for tests that check
// that an error names what it should.

#include <functional>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv::test {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace qv::test
