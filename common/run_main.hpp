#pragma once
/// The main() shared by the executables: the command line of common/cli.hpp, --help, and the
/// mapping of the errors the program's body throws to "<program>: <message>" lines on standard
/// error and the exit codes of docs/interface.md (0 ok, 1 input, 2 breakdown, 3 I/O).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"

namespace geo {

/// What differs between the executables' main().
struct MainSpec {
  std::string program;  ///< "elementtest": every message starts with "elementtest: "
  std::string usage;    ///< printed after a command-line error (stderr) and for --help (stdout)
  /// Printed after the usage for --help (e.g. the models' help); none when empty.
  std::function<std::string()> help_extra;
  /// Printed between a command-line error and the usage ("\n", "\n\n" for a blank line).
  std::string usage_separator = "\n";
  /// An InputError that names no file is reported as naming the input file.
  bool input_error_names_input = true;
  /// Exit code of any other std::exception ("<program>: internal error: <what>"); when empty,
  /// such an exception is not caught.
  std::optional<int> internal_error_exit = kExitBreakdown;
  /// When set: removes the program's own options from the arguments (argv[0] included) before
  /// parse_command_line; throws std::invalid_argument on a bad one (a command-line error).
  std::function<void(std::vector<char*>&)> take_options;
};

/// The program's work once the command line is parsed; returns the exit code.
using MainBody = std::function<int(const CommandLine&)>;

/// Parses argv (a command-line error: the message, the usage and exit 1), prints the help for
/// --help (exit 0), else runs `body`; InputError -> exit 1, IoError -> exit 3, an unchecked
/// nlohmann::json exception -> exit 1 (naming the input file), std::bad_alloc -> exit 1 (out of
/// memory before the run; runs report it as a breakdown themselves), any other std::exception
/// -> spec.internal_error_exit. Command-line errors (also an empty or non-UTF-8 file or folder
/// name, `-o ''`) -> exit 1.
int run_main(int argc, char** argv, const MainSpec& spec, const MainBody& body);

}  // namespace geo
