// Fast text output for the writers: numbers formatted with std::to_chars into a buffer that is
// flushed to the stream in large blocks (an ostream << double per number costs several times more).
// Doubles are written in the shortest form that reads back to the identical double (at most 17
// significant digits), so every text format round-trips coordinates exactly through a correctly
// rounding reader.
#pragma once
#include <charconv>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>

namespace meshsmooth {

class TextWriter {
 public:
  explicit TextWriter(std::ostream& out) : out_(out) { buf_.reserve(kFlushAt + 64); }
  ~TextWriter() { flush(); }
  TextWriter(const TextWriter&) = delete;
  TextWriter& operator=(const TextWriter&) = delete;

  TextWriter& operator<<(std::string_view s) {
    buf_.append(s);
    maybe_flush();
    return *this;
  }
  TextWriter& operator<<(char c) {
    buf_.push_back(c);
    maybe_flush();
    return *this;
  }
  TextWriter& operator<<(double v) { return number(v); }
  TextWriter& operator<<(int64_t v) { return number(v); }
  TextWriter& operator<<(uint64_t v) { return number(v); }
  TextWriter& operator<<(uint32_t v) { return number(v); }
  TextWriter& operator<<(int v) { return number(v); }

  void flush() {
    out_.write(buf_.data(), std::streamsize(buf_.size()));
    buf_.clear();
  }

 private:
  static constexpr size_t kFlushAt = 1 << 16;

  template <typename T>
  TextWriter& number(T v) {
    char tmp[32];
    auto res = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, size_t(res.ptr - tmp));
    maybe_flush();
    return *this;
  }
  void maybe_flush() {
    if (buf_.size() >= kFlushAt) flush();
  }

  std::ostream& out_;
  std::string buf_;
};

}  // namespace meshsmooth
