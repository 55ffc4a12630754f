#pragma once
// The command line on CLI11: each subcommand declares each of its options once — name, help,
// default, range — with the helpers here, and CLI11 generates the help (`--help` anywhere),
// takes `--opt value` and `--opt=value`, and refuses unknown, missing and repeated options. The
// values parse by the project's own rules (finite numbers only; errors name the option, the
// value and the range), so every command reads them alike.

#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "quatviz/core/error.hpp"

// CLI11's types, named here only: cli.cpp alone includes CLI11 (a large header library), so the
// commands compile without it.
namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace qv::app {

// A command line that parses but asks for something the command cannot do as given (a missing
// choice between options): reported as CLI11's own errors are, with exit status 2.
class UsageError : public Error {
 public:
  using Error::Error;
};


// What runs a subcommand once its command line is parsed; with parse_only it checks what the
// options say together and returns 0 before touching any file (the seam the fuzzers use).
using Runner = std::function<int(bool parse_only)>;

// A subcommand: its name, its one-line summary, and the function that declares its options on
// its CLI11 app (with a description and footer for the help) and returns its runner.
struct CommandSpec {
  std::string_view name, summary;
  Runner (*declare)(CLI::App& app);
};

// The subcommands of this build, in the order `quatviz --help` lists them.
std::span<const CommandSpec> all_commands();
// The data tools alone (interp, frames, convert, project, apply, random, mean, align): what the
// argument fuzzer drives.
std::span<const CommandSpec> data_tool_commands();

// Parses `args` (the words after the program's name) against `commands` and runs the chosen one:
// its exit status; 0 after printing help; 2 with a message on stderr for a command line CLI11
// refuses; 1 for a qv::Error (the message names the command).
int run_command_line(std::span<const std::string> args, std::span<const CommandSpec> commands);
// The same without running: throws qv::Error for a command line that would fail (CLI11's refusals
// too, with their messages), else returns 0, as for --help (the argument fuzzer's entry point).
int parse_command_line(std::span<const std::string> args, std::span<const CommandSpec> commands);

// The command's help text after its options: what it does, its examples.
void describe(CLI::App& app, const std::string& text);
// A positional argument (a demo's name), required or not.
CLI::Option* positional_option(CLI::App& app, const std::string& name, std::string& into, const std::string& help,
                               bool required);
// The option must be given.
void require(CLI::Option* option);
// Takes any arguments (a command this build lacks, which says so when run).
void accept_any_arguments(CLI::App& app);

// A text option (a path, a name); `into` holds its default, shown in the help when not empty.
CLI::Option* text_option(CLI::App& app, const std::string& name, std::string& into, const std::string& help);
// The same with no default: empty unless given (so a command can tell whether it was), the
// default it stands for shown in the help when not empty.
CLI::Option* text_option(CLI::App& app, const std::string& name, std::optional<std::string>& into,
                         const std::string& help, const std::string& shown_default = {});
// A finite number in [lo, hi] (the range and the default shown in the help).
CLI::Option* number_option(CLI::App& app, const std::string& name, double& into, const std::string& help,
                           double lo = -std::numeric_limits<double>::max(),
                           double hi = std::numeric_limits<double>::max());
// The same with no default: empty unless given.
CLI::Option* number_option(CLI::App& app, const std::string& name, std::optional<double>& into,
                           const std::string& help, double lo = -std::numeric_limits<double>::max(),
                           double hi = std::numeric_limits<double>::max());
// An integer in [lo, hi].
CLI::Option* integer_option(CLI::App& app, const std::string& name, long& into, const std::string& help, long lo,
                            long hi);
// The same with no default: empty unless given.
CLI::Option* integer_option(CLI::App& app, const std::string& name, std::optional<long>& into, const std::string& help,
                            long lo, long hi);
// A flag; given twice is an error like any repeated option.
CLI::Option* flag_option(CLI::App& app, const std::string& name, bool& into, const std::string& help);
// An option given any number of times, one value each (--set NAME=VALUE), in order.
CLI::Option* repeated_option(CLI::App& app, const std::string& name, std::vector<std::string>& into,
                             const std::string& help);

}  // namespace qv::app
