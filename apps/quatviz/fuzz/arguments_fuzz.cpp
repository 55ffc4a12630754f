// Fuzzes the argument parsing of the data tools: the input's lines are argv, the first choosing
// the command (interp, frames, convert, project). Each command validates its arguments and
// stops before any file (parse_only): it must accept or throw qv::Error, nothing else.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "quatviz/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> tokens;
  std::size_t start = 0;
  while (start <= text.size() && tokens.size() < 64) {
    const std::size_t end = text.find('\n', start);
    tokens.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (tokens.empty()) return 0;
  std::vector<std::string_view> args(tokens.begin() + 1, tokens.end());
  try {
    const std::string& command = tokens[0];
    if (command == "interp") qv::app::run_interp(args, true);
    else if (command == "frames") qv::app::run_frames(args, true);
    else if (command == "convert") qv::app::run_convert(args, true);
    else if (command == "project") qv::app::run_project(args, true);
  } catch (const qv::Error&) {
  }
  return 0;
}
