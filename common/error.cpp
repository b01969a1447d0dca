#include "common/error.hpp"

#include <cstdio>

namespace geo {

namespace {

/// `s` for a one-line message: control characters (a NUL, a newline in a key) as \xNN, and cut
/// to `limit` bytes (at a UTF-8 character boundary) with the length said.
std::string printable(const std::string& s, std::size_t limit, bool keep_newlines = false) {
  std::string out;
  std::size_t i = 0;
  for (; i < s.size() && out.size() < limit; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && !(keep_newlines && c == '\n')) || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (i < s.size()) {
    while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
    if (!out.empty() && (static_cast<unsigned char>(out.back()) & 0x80)) out.pop_back();
    out += "... (" + std::to_string(s.size()) + " bytes)";
  }
  return out;
}

std::string compose(const std::string& file, const std::string& path, const std::string& msg) {
  std::string out;
  if (!file.empty()) out.append(printable(file, kMaxMessageFileChars)).append(": ");
  if (!path.empty()) out.append(printable(path, kMaxMessagePathChars)).append(": ");
  out.append(printable(msg, kMaxMessageChars, /*keep_newlines=*/true));
  return out;
}

}  // namespace

InputError::InputError(std::string file, std::string path, std::string message)
    : std::runtime_error(compose(file, path, message)),
      file_(std::move(file)),
      path_(std::move(path)),
      message_(std::move(message)) {}

InputError InputError::with_file(const std::string& file) const {
  if (!file_.empty()) return *this;
  return InputError(file, path_, message_);
}

}  // namespace geo
