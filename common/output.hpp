#pragma once
/// Output folders, atomic file writes, number formatting and build information.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace geo {

/// Creates `dir` (and parents). An existing non-empty folder is refused (IoError) unless
/// `overwrite`; then the files of `dir` (not of sub-folders) that match one of `known_files`
/// (names, one '*' wildcard allowed: "particles_*.vtp") and left-over "*.tmp.*" files are
/// removed, so no output of an earlier run stays beside the new ones. Other files are kept.
/// Throws IoError when it cannot be created, written or cleared.
void prepare_output_dir(const std::string& dir, bool overwrite,
                        const std::vector<std::string>& known_files = {});

/// Writes `content` to `path` via a temporary file and rename, so a reader never sees a
/// half-written file. Throws IoError; the temporary file is removed on every failure.
void atomic_write(const std::string& path, const std::string& content);

/// Shortest round-trip decimal form of x ("nan", "inf", "-inf" for non-finite values).
std::string format_double(double x);

/// A CSV table kept in memory and flushed atomically (so rows computed so far survive a
/// failure: call flush() after each output or at the end).
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  /// `blank_nan`: a NaN is written as an empty cell (a value that does not exist, e.g. the
  /// second reversal of a cycle cut by a stop), otherwise as "nan".
  void add_row(const std::vector<double>& row, bool blank_nan = false);
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_; }
  /// Every value added, row after row (in-memory readers, e.g. the Python package: the same
  /// doubles the text holds, since format_double round-trips).
  const std::vector<double>& values() const { return values_; }
  std::string text() const { return text_header() + body_; }
  void write(const std::string& path) const { atomic_write(path, text()); }

 private:
  std::string text_header() const;
  std::vector<std::string> header_;
  std::string body_;
  std::vector<double> values_;
  std::size_t rows_ = 0;
};

/// Program version, git revision, compiler and library versions.
nlohmann::json build_info();

/// The project's conventions block for meta.json files.
nlohmann::json conventions();

/// Default output folder "out/<stem of input>".
std::string default_output_dir(const std::string& input_file);

/// Folder part of a path ("" -> ".").
std::string parent_dir(const std::string& path);

/// Resolves `ref` relative to the folder of `from_file` (absolute refs are kept).
std::string resolve_relative(const std::string& from_file, const std::string& ref);

}  // namespace geo
