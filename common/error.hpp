#pragma once
/// Error types shared by every component; executables map them to exit codes
/// (InputError -> 1, IoError -> 3; see docs/interface.md).
#include <cstddef>
#include <stdexcept>
#include <string>

namespace geo {

/// Lengths of the parts of an InputError's what(): longer ones are cut ("... (N bytes)") and
/// control characters are shown as \xNN, so a hostile input never floods standard error.
inline constexpr std::size_t kMaxMessageFileChars = 512;
inline constexpr std::size_t kMaxMessagePathChars = 256;
inline constexpr std::size_t kMaxMessageChars = 1024;

/// Invalid input. `file` may be empty while the error travels up; the reader that
/// knows the file fills it in. what() is "file: /json/path: message".
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string path, std::string message);
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const std::string& message() const { return message_; }
  /// A copy that names `file` when none was set yet.
  InputError with_file(const std::string& file) const;

 private:
  std::string file_, path_, message_;
};

/// A file could not be read or written.
class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace geo
