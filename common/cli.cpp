#include "common/cli.hpp"

#include <stdexcept>

#include "common/output.hpp"

namespace geo {

namespace {

/// Names end up in meta.json (JSON strings are UTF-8): refuse one that is not valid UTF-8.
void check_name(const std::string& s, const char* what) {
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    bool ok = n >= 0 && c != 0xC0 && c != 0xC1;
    for (int k = 1; ok && k <= n; ++k)
      ok = i + k < s.size() && (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
    if (!ok) throw std::invalid_argument(std::string(what) + " name is not valid UTF-8");
    i += static_cast<std::size_t>(n) + 1;
  }
}

}  // namespace

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine cl;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      cl.help = true;
    } else if (a == "-o" || a == "--output") {
      if (i + 1 >= argc) throw std::invalid_argument("-o needs a folder");
      cl.output_dir = argv[++i];
      if (cl.output_dir.empty()) throw std::invalid_argument("-o needs a non-empty folder name");
      check_name(cl.output_dir, "output folder");
    } else if (a == "--overwrite") {
      cl.overwrite = true;
    } else if (a == "-q" || a == "--quiet") {
      cl.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw std::invalid_argument("unknown option " + a);
    } else if (a.empty()) {
      throw std::invalid_argument("empty input file name");
    } else if (cl.input.empty()) {
      check_name(a, "input file");
      cl.input = a;
    } else {
      throw std::invalid_argument("more than one input file given");
    }
  }
  if (!cl.help && cl.input.empty()) throw std::invalid_argument("no input file given");
  if (cl.output_dir.empty() && !cl.input.empty()) cl.output_dir = default_output_dir(cl.input);
  return cl;
}

}  // namespace geo
