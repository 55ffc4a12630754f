// Fuzzes the CSV reader with arbitrary bytes as a file of quaternions (optionally timed): it
// must either read rows of finite numbers or throw qv::Error — never crash, hang or accept NaN.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "csv.hpp"
#include "quatviz/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::FILE* f = ::fmemopen(const_cast<std::uint8_t*>(data), size, "r");
  if (!f) return 0;
  try {
    qv::app::CsvReader reader(f, "<fuzz>");
    const std::string_view cols[] = {"t", "w", "x", "y", "z"};
    const std::string_view optional[] = {"t"};
    reader.select(cols, optional);
    double v[5] = {0, 0, 0, 0, 0};
    while (reader.next(v)) {
      for (std::size_t i = 0; i < 5; ++i)
        if (reader.has(i) && !std::isfinite(v[i])) std::abort();  // the reader promised finite values
    }
  } catch (const qv::Error&) {
  }
  std::fclose(f);
  return 0;
}
