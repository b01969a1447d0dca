// The shared JSON reader and output helpers against hostile input (issue 14, classes 1-3, 5,
// 8, 10-12): every case gives an InputError (exit 1) with the file and the JSON path, or an
// IoError (exit 3), never an abort, a wrap-around or a silent choice.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "common/cli.hpp"
#include "common/error.hpp"
#include "common/json_input.hpp"
#include "common/output.hpp"

using namespace geo;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

/// The InputError `f` throws (REQUIREs one).
template <class F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError thrown");
  return InputError("", "", "");
}

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("geo_json_input_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

}  // namespace

TEST_CASE("class 1: a number that overflows a double names the file and the JSON path") {
  const InputError e =
      input_error([] { parse_json_text(R"({"a": {"b": [1, 1e999]}})", "x.json"); });
  CHECK(e.file() == "x.json");
  CHECK(e.path() == "/a/b/1");
  CHECK_THAT(e.message(), Contains("overflow"));
  const InputError k =
      input_error([] { parse_json_text(R"({"loading": {"gamma": -1e400}})", "y"); });
  CHECK(k.path() == "/loading/gamma");
  // Large but finite, and integers beyond 64 bits (read as doubles), are numbers.
  CHECK(parse_json_text(R"({"a": 1e308, "b": 123456789012345678901234567890})", "z")["a"] == 1e308);
}

TEST_CASE("class 2: nesting is bounded at kMaxJsonDepth levels") {
  CHECK_NOTHROW(parse_json_text(nested(kMaxJsonDepth), "ok.json"));
  const InputError e = input_error([] { parse_json_text(nested(kMaxJsonDepth + 1), "d.json"); });
  CHECK_THAT(e.message(), Contains("nested deeper than 64"));
  // 100,000 levels inside a value: rejected at the first level beyond the bound, with its path.
  const std::string deep = R"({"title": )" + nested(100000) + "}";
  const InputError f = input_error([&] { parse_json_text(deep, "deep.json"); });
  CHECK(f.path().rfind("/title/0/0/", 0) == 0);
  CHECK(f.path().size() < 300);
}

TEST_CASE("class 3: only regular files up to the size limit are read") {
  const InputError dev = input_error([] { load_json_file("/dev/zero"); });
  CHECK(dev.file() == "/dev/zero");
  CHECK_THAT(dev.message(), Contains("not a regular file"));
  const fs::path dir = scratch("size");
  CHECK_THAT(input_error([&] { load_json_file(dir.string()); }).message(),
             Contains("not a regular file (a folder)"));
  const fs::path big = dir / "big.json";
  std::ofstream(big) << "{}";
  fs::resize_file(big, kMaxInputFileBytes + 1);  // sparse: no 16 MiB written
  const InputError b = input_error([&] { load_json_file(big.string()); });
  CHECK_THAT(b.message(), Contains("larger than the limit of 16777216 bytes"));
  const InputError m = input_error([&] { load_json_file((dir / "missing.json").string()); });
  CHECK_THAT(m.message(), Contains("cannot open file"));
}

TEST_CASE("class 5: integer keys are range-checked, never wrapped") {
  const Json j = parse_json_text(
      R"({"huge": 1e300, "neg": -1e300, "big": 2147483648, "half": 3.5, "ok": 7, "okf": 8.0,
          "u": 18446744073709551615})",
      "i.json");
  ObjectReader r(j, "/x", "i.json");
  const InputError h = input_error([&] { r.integer_in("huge", 1, 1000000); });
  CHECK(h.path() == "/x/huge");
  CHECK_THAT(h.message(), Contains("must be an integer in [1, 1000000], got 1e+300"));
  CHECK_THAT(input_error([&] { r.integer("neg"); }).message(), Contains("must be an integer in"));
  CHECK_THAT(input_error([&] { r.integer("big"); }).message(),
             Contains("[-2147483648, 2147483647]"));
  CHECK_THAT(input_error([&] { r.integer_in("u", 0, 10); }).message(), Contains("[0, 10]"));
  CHECK_THAT(input_error([&] { r.integer("half"); }).message(), Contains("expected an integer"));
  CHECK(r.integer("ok") == 7);
  CHECK(r.integer_in("okf", 1, 10) == 8);
  CHECK(r.integer_in("absent", 1, 10, 4) == 4);
}

TEST_CASE("class 8: duplicate keys and NUL bytes in file names are refused") {
  const InputError d =
      input_error([] { parse_json_text(R"({"loading": {"gamma": 1, "gamma": 2}})", "dup.json"); });
  CHECK(d.path() == "/loading/gamma");
  CHECK_THAT(d.message(), Contains("duplicate key"));
  const InputError z = input_error([] { load_json_file(std::string("a\0b.json", 8)); });
  CHECK_THAT(z.message(), Contains("NUL byte"));
  CHECK(z.file() == "a");
  // -o '' and an empty input name are command-line errors, not the default folder.
  std::vector<std::string> args = {"elementtest", "case.json", "-o", ""};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  CHECK_THROWS_WITH(parse_command_line(4, argv.data()), Contains("-o needs a non-empty folder"));
  std::vector<std::string> args2 = {"elementtest", ""};
  std::vector<char*> argv2;
  for (auto& a : args2) argv2.push_back(a.data());
  CHECK_THROWS_WITH(parse_command_line(2, argv2.data()), Contains("empty input file name"));
}

TEST_CASE("class 11: a misspelled key is named before the required key it displaced") {
  const Json j = parse_json_text(R"({"lambda": 0.2, "kapa": 0.02})", "m.json");
  ObjectReader r(j, "/material/parameters", "m.json");
  CHECK(r.number("lambda") == 0.2);
  const InputError e = input_error([&] { r.number("kappa"); });
  CHECK(e.path() == "/material/parameters/kapa");
  CHECK_THAT(e.message(), Contains("unknown key; did you mean \"kappa\"?"));
  CHECK_THAT(e.message(), Contains("required and missing"));
  // Without a look-alike the missing key itself is named.
  ObjectReader s(j, "/material/parameters", "m.json");
  CHECK(input_error([&] { s.number("M"); }).path() == "/material/parameters/M");
}

TEST_CASE("class 12: a long bad value is cut in the message, control bytes escaped") {
  const std::string big(400000, 'x');
  const Json j = {{"rate", big}, {"title", std::string("a\nb\0c", 5)}};
  ObjectReader r(j, "", "f.json");
  const InputError e = input_error([&] {
    r.choice("rate", {"green_naghdi", "jaumann"}, "green_naghdi");
  });
  CHECK(std::string(e.what()).size() < 2000);
  CHECK_THAT(e.what(), Contains("(400002 characters)"));
  const InputError k =
      input_error([] { throw InputError("f.json", std::string("/a\0b", 4), "m"); });
  CHECK_THAT(k.what(), Contains("/a\\x00b"));
  CHECK(brief(Json(std::string(100, 'y'))).size() < 120);
}

TEST_CASE("class 12: an existing file that cannot be read is an I/O error (exit 3)") {
  if (::geteuid() == 0) {
    WARN("running as root, which reads any file: the unreadable-file case is not testable");
    return;
  }
  const fs::path f = scratch("unreadable") / "case.json";
  std::ofstream(f) << "{}";
  fs::permissions(f, fs::perms::none);
  CHECK_THROWS_AS(load_json_file(f.string()), IoError);
}

TEST_CASE("class 10: a failed write leaves no temporary file; --overwrite clears known files") {
  const fs::path dir = scratch("write");
  // A disk-full stand-in: a file-size limit makes the write fail (EFBIG; SIGXFSZ ignored).
  rlimit old{};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
  auto* old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
  bool threw = false;
  try {
    atomic_write((dir / "history.csv").string(), std::string(1 << 20, 'x'));
  } catch (const IoError& e) {
    threw = true;
    CHECK_THAT(e.what(), Contains("write failed"));
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, old_handler);
  CHECK(threw);
  CHECK(fs::is_empty(dir));  // neither history.csv nor history.csv.tmp.<pid>

  // --overwrite: the program's known files and left-over temporaries go, other files stay.
  for (const char* f :
       {"meta.json", "replay.json", "particles_000010.vtp", "x.csv.tmp.123", "notes.txt"})
    std::ofstream(dir / f) << "old";
  fs::create_directories(dir / "runs");
  CHECK_THROWS_AS(prepare_output_dir(dir.string(), false, {"meta.json"}), IoError);
  prepare_output_dir(dir.string(), true, {"meta.json", "replay.json", "particles_*.vtp"});
  CHECK_FALSE(fs::exists(dir / "meta.json"));
  CHECK_FALSE(fs::exists(dir / "replay.json"));
  CHECK_FALSE(fs::exists(dir / "particles_000010.vtp"));
  CHECK_FALSE(fs::exists(dir / "x.csv.tmp.123"));
  CHECK(fs::exists(dir / "notes.txt"));
  CHECK(fs::is_directory(dir / "runs"));
}
