#include "core/io/detail/text_scanner.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace meshsmooth {

bool parse_double(std::string_view tok, double& value) {
  // from_chars rejects a leading '+', which other tools write.
  if (tok.size() > 1 && tok[0] == '+' && tok[1] != '-') tok.remove_prefix(1);
  const char* end = tok.data() + tok.size();
  auto [ptr, ec] = std::from_chars(tok.data(), end, value, std::chars_format::general);
  return ec == std::errc() && ptr == end;
}

bool is_out_of_range_number(std::string_view tok) {
  if (tok.size() > 1 && tok[0] == '+' && tok[1] != '-') tok.remove_prefix(1);
  const char* end = tok.data() + tok.size();
  double value;
  auto [ptr, ec] = std::from_chars(tok.data(), end, value, std::chars_format::general);
  return ec == std::errc::result_out_of_range && ptr == end;
}

bool parse_int64(std::string_view tok, int64_t& value) {
  if (tok.size() > 1 && tok[0] == '+' && tok[1] != '-') tok.remove_prefix(1);
  const char* end = tok.data() + tok.size();
  auto [ptr, ec] = std::from_chars(tok.data(), end, value);
  return ec == std::errc() && ptr == end;
}

size_t find_control_byte(std::string_view text) {
  // Blocks of 64 bytes tested without an early exit, so the compiler vectorises the test (this
  // runs over every byte of every text file); only a block that holds a bad byte is searched.
  constexpr size_t kBlock = 64;
  const auto bad = [](unsigned char c) { return c < 0x20 && c != '\t' && c != '\n' && c != '\r'; };
  const unsigned char* p = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t start = 0; start < n; start += kBlock) {
    const size_t len = n - start < kBlock ? n - start : kBlock;
    unsigned char any = 0;
    for (size_t i = 0; i < len; ++i) any |= static_cast<unsigned char>(bad(p[start + i]));
    if (!any) continue;
    for (size_t i = 0; i < len; ++i)
      if (bad(p[start + i])) return start + i;
  }
  return std::string_view::npos;
}

void check_text_bytes(std::string_view text, const std::string& name) {
  const size_t i = find_control_byte(text);
  if (i == std::string_view::npos) return;
  const unsigned char c = static_cast<unsigned char>(text[i]);
  long long line = 1;
  for (size_t j = 0; j < i; ++j)
    if (text[j] == '\n' || (text[j] == '\r' && (j + 1 >= i || text[j + 1] != '\n'))) ++line;
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", c);
  throw file_error(name, line,
                   std::string("control character ") + hex + " in a text file (binary data?)");
}

std::string quote_token(std::string_view tok) {
  std::string out;
  for (char c : tok.substr(0, 24)) {
    unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) return "binary data";
    out += c;
  }
  if (tok.size() > 24) out += "...";
  return "'" + out + "'";
}

TextScanner::TextScanner(std::string_view text, const std::string& name, char comment)
    : text_(text), name_(name), comment_(comment) {
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte-order mark
}

bool TextScanner::at_line_end() const {
  return pos_ >= text_.size() || text_[pos_] == '\n' || text_[pos_] == '\r';
}

void TextScanner::skip_blanks_in_line() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comment_ != '\0' && c == comment_) {
      while (!at_line_end()) ++pos_;
    } else {
      break;
    }
  }
}

void TextScanner::skip_line() {
  while (!at_line_end()) ++pos_;
  if (pos_ < text_.size()) {
    if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
    ++line_;
  }
}

bool TextScanner::line_is_empty() {
  skip_blanks_in_line();
  return at_line_end();
}

bool TextScanner::skip_blank_lines() {
  for (;;) {
    skip_blanks_in_line();
    if (pos_ >= text_.size()) return false;
    if (!at_line_end()) return true;
    skip_line();
  }
}

std::string_view TextScanner::take_token() {
  token_line_ = line_;
  size_t start = pos_;
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') break;
    if (comment_ != '\0' && c == comment_) break;
    ++pos_;
  }
  return text_.substr(start, pos_ - start);
}

std::string_view TextScanner::next_token() {
  if (!skip_blank_lines()) {
    token_line_ = line_;
    return {};
  }
  return take_token();
}

std::string_view TextScanner::line_token() {
  skip_blanks_in_line();
  if (at_line_end()) {
    token_line_ = line_;
    return {};
  }
  return take_token();
}

std::string_view TextScanner::rest_of_line() {
  token_line_ = line_;
  size_t start = pos_;
  while (!at_line_end()) ++pos_;
  std::string_view rest = text_.substr(start, pos_ - start);
  skip_line();
  return rest;
}

double TextScanner::to_real(std::string_view tok, const char* what) const {
  if (tok.empty()) throw error(std::string("file ends where ") + what + " was expected");
  double v;
  if (!parse_double(tok, v)) {
    if (is_out_of_range_number(tok))
      throw error(std::string(what) + " " + quote_token(tok) +
                  " is out of range (beyond the largest or smallest double)");
    throw error(std::string("expected ") + what + ", found " + quote_token(tok));
  }
  if (!std::isfinite(v)) throw error(std::string("non-finite ") + what + " " + quote_token(tok));
  return v;
}

int64_t TextScanner::to_integer(std::string_view tok, const char* what) const {
  if (tok.empty()) throw error(std::string("file ends where ") + what + " was expected");
  int64_t v;
  if (!parse_int64(tok, v))
    throw error(std::string("expected ") + what + " (an integer), found " + quote_token(tok));
  return v;
}

double TextScanner::real(const char* what) {
  return to_real(next_token(), what);
}
int64_t TextScanner::integer(const char* what) {
  return to_integer(next_token(), what);
}

double TextScanner::line_real(const char* what) {
  std::string_view tok = line_token();
  if (tok.empty()) throw error(std::string("missing ") + what + " on this line");
  return to_real(tok, what);
}

int64_t TextScanner::line_integer(const char* what) {
  std::string_view tok = line_token();
  if (tok.empty()) throw error(std::string("missing ") + what + " on this line");
  return to_integer(tok, what);
}

size_t TextScanner::count(const char* what, size_t min_bytes) {
  int64_t n = integer(what);
  if (n < 0) throw error(std::string("negative ") + what + " " + std::to_string(n));
  // Also bounded by the 32-bit indices of Mesh.
  if (uint64_t(n) > bytes_left() / min_bytes || uint64_t(n) > 0xfffffffeu)
    throw error(std::string(what) + " " + std::to_string(n) + " is more than the " +
                std::to_string(bytes_left()) + " bytes left in the file can hold");
  return size_t(n);
}

}  // namespace meshsmooth
