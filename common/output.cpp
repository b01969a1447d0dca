#include "common/output.hpp"

#include <sundials/sundials_config.h>
#include <unistd.h>

#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/version.hpp"

namespace fs = std::filesystem;

namespace geo {

namespace {

/// True when `name` matches `pattern` (one optional '*' standing for any characters).
bool matches(const std::string& name, const std::string& pattern) {
  const auto star = pattern.find('*');
  if (star == std::string::npos) return name == pattern;
  const std::string pre = pattern.substr(0, star), post = pattern.substr(star + 1);
  return name.size() >= pre.size() + post.size() && name.compare(0, pre.size(), pre) == 0 &&
         name.compare(name.size() - post.size(), post.size(), post) == 0;
}

}  // namespace

void prepare_output_dir(const std::string& dir, bool overwrite,
                        const std::vector<std::string>& known_files) {
  std::error_code ec;
  if (dir.empty()) throw IoError("empty output folder name");
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw IoError(dir + ": exists and is not a folder");
    if (!fs::is_empty(dir, ec) && !overwrite)
      throw IoError(dir + ": output folder is not empty (use --overwrite)");
  } else {
    fs::create_directories(dir, ec);
    if (ec) throw IoError(dir + ": cannot create output folder: " + ec.message());
  }
  // Check writability now, before any computation.
  const std::string probe = (fs::path(dir) / ".write_test").string();
  {
    std::ofstream out(probe);
    if (!out) throw IoError(dir + ": output folder is not writable");
  }
  fs::remove(probe, ec);
  if (!overwrite) return;
  // --overwrite: the files an earlier run of the program left (and temporary files of an
  // interrupted write) go, so no stale file sits beside the new outputs.
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const std::string name = entry.path().filename().string();
    bool known = name.find(".tmp.") != std::string::npos;
    for (const auto& pattern : known_files) known = known || matches(name, pattern);
    if (known && !fs::remove(entry.path(), ec))
      throw IoError(entry.path().string() +
                    ": cannot remove the earlier run's file: " + ec.message());
  }
}

void atomic_write(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::error_code ec;
  bool written = false;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out << content;
      out.flush();
      written = static_cast<bool>(out);
      out.close();
      written = written && !out.fail();
    } else {
      fs::remove(tmp, ec);
      throw IoError(path + ": cannot write");
    }
  }
  if (!written) {  // disk full, file size limit, ...: no half-written temporary stays behind
    fs::remove(tmp, ec);
    throw IoError(path + ": write failed (disk full?)");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw IoError(path + ": cannot rename temporary file: " + ec.message());
  }
}

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

std::string CsvTable::text_header() const {
  std::string s;
  for (std::size_t i = 0; i < header_.size(); ++i) s += (i ? "," : "") + header_[i];
  return s + "\n";
}

void CsvTable::add_row(const std::vector<double>& row, bool blank_nan) {
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i) body_ += ',';
    if (!(blank_nan && std::isnan(row[i]))) body_ += format_double(row[i]);
  }
  body_ += '\n';
  values_.insert(values_.end(), row.begin(), row.end());
  ++rows_;
}

nlohmann::json build_info() {
  return {
      {"program_version", GEO_VERSION},
      {"git_revision", GEO_GIT_REVISION},
      {"compiler", std::string("g++ ") + __VERSION__},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"sundials", SUNDIALS_VERSION},
      {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_PATCH)}};
}

nlohmann::json conventions() {
  return {
      {"stress", "Cauchy stress, tension positive, full 3x3 (plane strain keeps sig_zz)"},
      {"p", "p = -tr(sigma)/3 (compression positive)"},
      {"q", "q = sqrt(3/2 s:s), s = sigma + p I"},
      {"axes",
       "x shear direction, y vertical (deposition/anisotropy axis, triaxial axis), z out of plane"},
      {"simple_shear", "x = X + gamma Y, F = I + gamma e_x (x) e_y; gamma is engineering shear"},
      {"triaxial", "eps_a = -ln F_yy, eps_v = -ln det F (compression positive)"},
      {"internal_variables",
       "ocr = 1/R, structure = 1/R*, zeta = sqrt(3/2)|beta|, v specific volume"},
      {"units", "as in the input file (the SYS Cam-clay data use kPa, m, t/m^3, s)"}};
}

std::string default_output_dir(const std::string& input_file) {
  return (fs::path("out") / fs::path(input_file).stem()).string();
}

std::string parent_dir(const std::string& path) {
  const fs::path p = fs::path(path).parent_path();
  return p.empty() ? "." : p.string();
}

std::string resolve_relative(const std::string& from_file, const std::string& ref) {
  const fs::path r(ref);
  if (r.is_absolute()) return ref;
  return (fs::path(parent_dir(from_file)) / r).lexically_normal().string();
}

}  // namespace geo
