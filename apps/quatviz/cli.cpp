#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <exception>
#include <iostream>

#include "quatviz/core/error.hpp"

namespace qv::app {

namespace {

std::string range_text(double lo, double hi) {
  const bool low = lo > -std::numeric_limits<double>::max(), high = hi < std::numeric_limits<double>::max();
  if (low && high) return " [" + detail::format_number(lo) + ", " + detail::format_number(hi) + "]";
  if (low) return " (>= " + detail::format_number(lo) + ")";
  if (high) return " (<= " + detail::format_number(hi) + ")";
  return "";
}

double checked_number(const std::string& name, const std::string& text, double lo, double hi) {
  const double v = parse_finite_number(text, name);
  if (v < lo || v > hi)
    throw Error(name + ": " + detail::format_number(v) + " is outside" +
                (range_text(lo, hi).empty() ? std::string(" the range") : range_text(lo, hi)));
  return v;
}

// The root app with every command of `commands` declared on it.
struct CommandLine {
  CLI::App root{"QuatViz: the geometry of quaternions, from Hanson's course notes.", "quatviz"};
  std::vector<std::pair<CLI::App*, Runner>> runners;

  explicit CommandLine(std::span<const CommandSpec> commands) {
    root.require_subcommand(1, 1);
    root.set_version_flag("--version", "quatviz 0.1.0");
    root.footer("'quatviz <command> --help' describes one command.");
    for (const CommandSpec& spec : commands) {
      CLI::App* sub = root.add_subcommand(std::string(spec.name), std::string(spec.summary));
      runners.emplace_back(sub, spec.declare(*sub));
    }
  }
  // The subcommand the parse has reached ("" before one).
  std::string command() const {
    for (const auto& [sub, runner] : runners)
      if (sub->parsed()) return sub->get_name();
    return "";
  }
  // The arguments the parse reached that no option of its command takes.
  std::vector<std::string> unknown() const {
    for (const auto& [sub, r] : runners)
      if (sub->parsed()) return sub->remaining();
    return root.remaining();
  }
  const Runner& runner() const {
    for (const auto& [sub, r] : runners)
      if (sub->parsed()) return r;
    throw Error("no command was given");
  }
  // --help anywhere: the help of the command it follows, whatever else the line holds (CLI11
  // checks option values before it looks for help).
  void parse(std::span<const std::string> args) {
    std::vector<std::string> words(args.begin(), args.end());
    if (std::any_of(words.begin(), words.end(), [](const std::string& w) { return w == "--help" || w == "-h"; })) {
      std::vector<std::string> help;
      for (const std::string& w : words) {
        const bool command = std::any_of(runners.begin(), runners.end(),
                                         [&](const auto& r) { return r.first->get_name() == w; });
        if (command) {
          help.push_back(w);
          break;
        }
      }
      help.emplace_back("--help");
      words = std::move(help);
    }
    std::vector<std::string> reversed(words.rbegin(), words.rend());
    root.parse(reversed);
  }
};

std::string prefixed(const std::string& command) { return command.empty() ? "quatviz" : "quatviz " + command; }

}  // namespace

int run_command_line(std::span<const std::string> args, std::span<const CommandSpec> commands) {
  CommandLine line(commands);
  if (args.size() == 1 && args[0] == "help") {
    std::cout << line.root.help();
    return 0;
  }
  try {
    line.parse(args);
  } catch (const CLI::CallForHelp&) {
    std::cout << line.root.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << line.root.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    const std::string command = line.command();
    if (args.empty()) {
      std::cerr << line.root.help();
      return 2;
    }
    // An argument the command does not know says more than what it then misses.
    const std::vector<std::string> unknown = line.unknown();
    const std::string what = unknown.empty()   ? std::string(e.what())
                             : command.empty() ? "unknown command '" + unknown.front() + "'"
                                               : "unknown argument '" + unknown.front() + "'";
    std::fprintf(stderr, "%s: %s (see '%s --help')\n", prefixed(command).c_str(), what.c_str(), prefixed(command).c_str());
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: %s\n", prefixed(line.command()).c_str(), e.what());
    return 1;
  }
  const std::string command = line.command();
  try {
    return line.runner()(false);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s (see '%s --help')\n", prefixed(command).c_str(), e.what(), prefixed(command).c_str());
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: %s\n", prefixed(command).c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", prefixed(command).c_str(), e.what());
    return 3;
  }
}

int parse_command_line(std::span<const std::string> args, std::span<const CommandSpec> commands) {
  CommandLine line(commands);
  try {
    line.parse(args);
  } catch (const CLI::Success&) {
    return 0;  // help (CallForHelp and CallForAllHelp are Success) and the version
  } catch (const CLI::ParseError& e) {
    throw Error(e.what());
  }
  return line.runner()(true);
}

void describe(CLI::App& app, const std::string& text) { app.footer(text); }

CLI::Option* positional_option(CLI::App& app, const std::string& name, std::string& into, const std::string& help,
                               bool required) {
  CLI::Option* o = app.add_option(name, into, help)->type_name("DEMO");
  if (required) o->required();
  return o;
}

void require(CLI::Option* option) { option->required(); }

void accept_any_arguments(CLI::App& app) { app.allow_extras(); }

CLI::Option* text_option(CLI::App& app, const std::string& name, std::string& into, const std::string& help) {
  CLI::Option* o = app.add_option(name, into, help)->type_name("TEXT");
  if (!into.empty()) o->default_str(into)->capture_default_str();
  return o;
}

CLI::Option* text_option(CLI::App& app, const std::string& name, std::optional<std::string>& into,
                         const std::string& help, const std::string& shown_default) {
  CLI::Option* o =
      app.add_option_function<std::string>(name, [&into](const std::string& text) { into = text; }, help)->type_name("TEXT");
  if (!shown_default.empty()) o->default_str(shown_default);
  return o;
}

CLI::Option* number_option(CLI::App& app, const std::string& name, double& into, const std::string& help, double lo,
                           double hi) {
  const std::string shown = " (default " + detail::format_number(into) + ")";
  return app
      .add_option_function<std::string>(
          name, [&into, name, lo, hi](const std::string& text) { into = checked_number(name, text, lo, hi); },
          help + range_text(lo, hi) + shown)
      ->type_name("NUMBER");
}

CLI::Option* number_option(CLI::App& app, const std::string& name, std::optional<double>& into,
                           const std::string& help, double lo, double hi) {
  return app
      .add_option_function<std::string>(
          name, [&into, name, lo, hi](const std::string& text) { into = checked_number(name, text, lo, hi); },
          help + range_text(lo, hi))
      ->type_name("NUMBER");
}

namespace {

std::string integer_range_text(long lo, long hi) {
  const long most = std::numeric_limits<long>::max();
  if (hi == most) return " (>= " + std::to_string(lo) + ")";
  return " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

long checked_integer(const std::string& name, const std::string& text, long lo, long hi) {
  const std::string range = integer_range_text(lo, hi);
  std::string_view t = text;
  if (t.size() > 1 && t.front() == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  long v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) throw Error(name + ": " + text + " is out of range" + range);
  if (ec != std::errc() || end != t.data() + t.size()) throw Error(name + ": '" + text + "' is not an integer");
  if (v < lo || v > hi) throw Error(name + ": " + std::to_string(v) + " is outside" + range);
  return v;
}

}  // namespace

CLI::Option* integer_option(CLI::App& app, const std::string& name, long& into, const std::string& help, long lo,
                            long hi) {
  return app
      .add_option_function<std::string>(
          name, [&into, name, lo, hi](const std::string& text) { into = checked_integer(name, text, lo, hi); },
          help + integer_range_text(lo, hi) + " (default " + std::to_string(into) + ")")
      ->type_name("INT");
}

CLI::Option* integer_option(CLI::App& app, const std::string& name, std::optional<long>& into, const std::string& help,
                            long lo, long hi) {
  return app
      .add_option_function<std::string>(
          name, [&into, name, lo, hi](const std::string& text) { into = checked_integer(name, text, lo, hi); },
          help + integer_range_text(lo, hi))
      ->type_name("INT");
}

CLI::Option* flag_option(CLI::App& app, const std::string& name, bool& into, const std::string& help) {
  // CLI11 2.1 converts a flag's value ("--times=x") with std::stoll and lets its exception escape;
  // the validator runs first and refuses every value but the words CLI11 reads as on or off.
  const CLI::Validator flag_value(
      [](std::string& value) -> std::string {
        static constexpr std::array<std::string_view, 12> kWords{"true", "false", "on",  "off", "yes", "no",
                                                                 "1",    "0",     "enable", "disable", "t", "f"};
        std::string lower = value;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
        if (std::find(kWords.begin(), kWords.end(), lower) != kWords.end()) return "";
        return "'" + value + "' is not a flag's value (give the flag alone, or =true / =false)";
      },
      "", "flag value");
  return app
      .add_flag_function(
          name,
          [&into, name](std::int64_t count) {
            if (count > 1) throw CLI::ArgumentMismatch(name + ": given " + std::to_string(count) + " times");
            into = count > 0;
          },
          help)
      ->check(flag_value);
}

CLI::Option* repeated_option(CLI::App& app, const std::string& name, std::vector<std::string>& into,
                             const std::string& help) {
  return app.add_option(name, into, help)->take_all()->expected(1)->allow_extra_args(false)->type_name("TEXT");
}

}  // namespace qv::app
