// A tokenizer over a whole file held in memory, shared by the text parsers. It tracks line numbers
// so that every error names the file and the line, accepts LF, CRLF and lone CR line ends, skips a
// UTF-8 byte-order mark, and converts numbers with std::from_chars (correctly rounded, no locale,
// no per-line allocation). Cost: one pass over the bytes; memory: none beyond the buffer.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "core/mesh/error.h"

namespace meshsmooth {

class TextScanner {
 public:
  /// `text` must outlive the scanner; `name` is used in messages. `comment` starts a comment that
  /// runs to the end of the line ('\0' for formats without comments).
  TextScanner(std::string_view text, const std::string& name, char comment = '\0');

  /// Next whitespace-separated token, crossing line ends and skipping comments; empty at the end.
  std::string_view next_token();
  /// Next token on the current line only; empty at the end of the line (the line end is not eaten).
  std::string_view line_token();
  /// True when only blanks (and a comment) remain on the current line.
  bool line_is_empty();
  /// Moves to the start of the next line.
  void skip_line();
  /// The rest of the current line without its line end; moves to the start of the next line.
  std::string_view rest_of_line();
  /// Skips blank lines and comment lines; false at the end of the text.
  bool skip_blank_lines();
  bool at_end() const { return pos_ >= text_.size(); }

  /// Token parsed as a finite double; throws naming `what` and the offending text.
  double real(const char* what);
  /// Token parsed as an integer; throws naming `what`.
  int64_t integer(const char* what);
  /// Same from the current line only; throws "missing `what`" at the end of the line.
  double line_real(const char* what);
  int64_t line_integer(const char* what);
  /// Reads a count from the header and checks that the rest of the file could hold `count` items
  /// of at least `min_bytes` bytes each, so a corrupt header never drives a huge allocation.
  size_t count(const char* what, size_t min_bytes);

  /// Line of the last token read (1-based).
  long long line() const { return token_line_; }
  size_t bytes_left() const { return text_.size() - pos_; }
  /// Byte offset of the next character (for formats whose body is binary after a text header).
  size_t position() const { return pos_; }
  const std::string& name() const { return name_; }
  /// "FILE:LINE: what" at the last token read.
  MeshError error(const std::string& what) const { return file_error(name_, token_line_, what); }

 private:
  void skip_blanks_in_line();
  bool at_line_end() const;
  std::string_view take_token();
  double to_real(std::string_view tok, const char* what) const;
  int64_t to_integer(std::string_view tok, const char* what) const;

  std::string_view text_;
  const std::string& name_;
  char comment_;
  size_t pos_ = 0;
  long long line_ = 1;        // line of pos_
  long long token_line_ = 1;  // line of the last token
};

/// Parses a whole token as a double (std::from_chars: correctly rounded, "nan"/"inf" accepted
/// here and rejected by the caller). False when the token is not entirely a number.
bool parse_double(std::string_view tok, double& value);
/// True when `tok` is a number in the syntax of a double but beyond its range (1e309, 1e-400): a
/// message then says "out of range" rather than "not a number".
bool is_out_of_range_number(std::string_view tok);
/// Parses a whole token as a signed 64-bit integer. False on junk or overflow.
bool parse_int64(std::string_view tok, int64_t& value);
/// Offset of the first byte below 0x20 other than tab, LF and CR in `text`, npos when none.
/// Vectorised; one pass, no allocation.
size_t find_control_byte(std::string_view text);
/// Throws "NAME:LINE: control character ..." at the first byte below 0x20 other than tab, LF and
/// CR in `text` (a binary or corrupt file read as text). One pass, no allocation.
void check_text_bytes(std::string_view text, const std::string& name);
/// A token made printable and short for an error message: 'abc', or 'binary data'.
std::string quote_token(std::string_view tok);

}  // namespace meshsmooth
