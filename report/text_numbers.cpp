#include "report/text_numbers.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace geo::report {

namespace {

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_word(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.';
}

/// Length of the number token starting at text[i] (a digit), 0 when it is not a decimal
/// number (an integer, or glued to a word on its right). Counts its significant digits.
std::size_t scan_number(std::string_view text, std::size_t i, int& significant) {
  const std::size_t start = i;
  bool point = false, exponent = false, leading = true;
  significant = 0;
  auto count = [&](char c) {
    if (c != '0') leading = false;
    if (!leading) ++significant;
  };
  while (i < text.size() && is_digit(text[i])) count(text[i++]);
  if (i < text.size() && text[i] == '.' && i + 1 < text.size() && is_digit(text[i + 1])) {
    point = true;
    ++i;
    while (i < text.size() && is_digit(text[i])) count(text[i++]);
  }
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    if (j < text.size() && is_digit(text[j])) {
      exponent = true;
      i = j;
      while (i < text.size() && is_digit(text[i])) ++i;
    }
  }
  // A following '.' + digit (a version "0.1.0") or a letter / '_' glues it to a word; a
  // sentence-ending '.' is fine.
  if (i < text.size()) {
    const char c = text[i];
    const bool dot_word = c == '.' && i + 1 < text.size() && is_word(text[i + 1]);
    if (dot_word || (c != '.' && is_word(c))) return 0;
  }
  if (!point && !exponent) return 0;
  return i - start;
}

}  // namespace

std::string round_numbers(std::string_view text, int significant) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    const bool starts = is_digit(c) && (i == 0 || !is_word(text[i - 1]));
    if (!starts) {
      out += c;
      ++i;
      continue;
    }
    int digits = 0;
    const std::size_t n = scan_number(text, i, digits);
    if (n == 0) {  // not a decimal number: copy the whole digit run
      while (i < text.size() && is_word(text[i])) out += text[i++];
      continue;
    }
    const std::string token(text.substr(i, n));
    if (digits <= significant) {
      out += token;
    } else {
      char buf[400];  // %g of any double with <= 17 digits fits
      const int digits_used = significant < 1 ? 1 : (significant > 17 ? 17 : significant);
      std::snprintf(buf, sizeof buf, "%.*g", digits_used, std::strtod(token.c_str(), nullptr));
      out += buf;
    }
    i += n;
  }
  return out;
}

}  // namespace geo::report
