#include "common/run_main.hpp"

#include <cstdio>
#include <exception>
#include <new>
#include <nlohmann/json.hpp>

#include "common/error.hpp"

namespace geo {

int run_main(int argc, char** argv, const MainSpec& spec, const MainBody& body) {
  const char* program = spec.program.c_str();
  CommandLine cl;
  try {
    std::vector<char*> args(argv, argv + argc);
    if (spec.take_options) spec.take_options(args);
    cl = parse_command_line(static_cast<int>(args.size()), args.data());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s%s%s", program, e.what(), spec.usage_separator.c_str(),
                 spec.usage.c_str());
    return kExitInput;
  }
  if (cl.help) {
    std::fputs(spec.usage.c_str(), stdout);
    if (spec.help_extra) std::fputs(spec.help_extra().c_str(), stdout);
    return kExitOk;
  }
  try {
    return body(cl);
  } catch (const InputError& e) {
    const InputError named = spec.input_error_names_input ? e.with_file(cl.input) : e;
    std::fprintf(stderr, "%s: %s\n", program, named.what());
    return kExitInput;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitIo;
  } catch (const nlohmann::json::exception& e) {
    // A JSON value the readers did not check (a bug to fix where it is read, but never an
    // abort): invalid input of the input file.
    std::fprintf(stderr, "%s: %s: invalid input (unchecked JSON value): %s\n", program,
                 cl.input.c_str(), e.what());
    return kExitInput;
  } catch (const std::bad_alloc&) {
    // The readers estimate the memory a run needs and refuse it beforehand (exit 1 with the
    // estimate); this is the safety net for an allocation that still fails before the run.
    std::fprintf(stderr, "%s: %s: out of memory: the input asks for more memory than is "
                 "available (docs/interface.md, \"Input limits\")\n", program, cl.input.c_str());
    return kExitInput;
  } catch (const std::exception& e) {
    if (!spec.internal_error_exit) throw;
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return *spec.internal_error_exit;
  }
}

}  // namespace geo
