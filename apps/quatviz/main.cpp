// quatviz: the one executable of QuatViz; its subcommands are declared in commands.hpp and
// parsed by CLI11 (cli.cpp).

#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return qv::app::run_command_line(args, qv::app::all_commands());
}
