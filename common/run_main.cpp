#include "common/run_main.hpp"

#include <cstdio>
#include <exception>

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
  } catch (const std::exception& e) {
    if (!spec.internal_error_exit) throw;
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return *spec.internal_error_exit;
  }
}

}  // namespace geo
