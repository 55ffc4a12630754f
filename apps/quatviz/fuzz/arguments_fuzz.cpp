// Fuzzes the command line of the data tools: the input's lines are argv, the first choosing the
// command (interp, frames, convert, project). The command line is parsed and its options checked
// together (parse_only), before any file: it must be accepted or refused with a qv::Error (the
// parser's refusals included), nothing else.

#include <cstdint>
#include <string>
#include <vector>

#include "cli.hpp"
#include "quatviz/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args;
  std::size_t start = 0;
  while (start <= text.size() && args.size() < 64) {
    const std::size_t end = text.find('\n', start);
    args.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  try {
    qv::app::parse_command_line(args, qv::app::data_tool_commands());
  } catch (const qv::Error&) {
  }
  return 0;
}
