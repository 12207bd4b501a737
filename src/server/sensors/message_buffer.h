#pragma once
// A growable text buffer for building sensor messages without per-call allocation. Numbers are written
// exactly as a C++ ostream with default settings writes them (printf "%g": 6 significant digits, no
// trailing zeros, "-0" for negative zero), which is what rcssserver clients expect byte for byte.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

namespace pg::server {

class MessageBuffer {
 public:
  MessageBuffer() { text_.reserve(4096); }

  void clear() { text_.clear(); }
  std::string_view view() const { return text_; }
  const std::string& str() const { return text_; }
  std::size_t size() const { return text_.size(); }

  MessageBuffer& put(char c) {
    text_.push_back(c);
    return *this;
  }
  MessageBuffer& put(std::string_view s) {
    text_.append(s);
    return *this;
  }
  MessageBuffer& putInt(long long v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    text_.append(buf, static_cast<std::size_t>(r.ptr - buf));
    return *this;
  }
  // Default ostream formatting of a double.
  MessageBuffer& putNumber(double v) {
    char buf[32];
    const std::size_t n = formatNumber(v, buf);
    text_.append(buf, n);
    return *this;
  }
  // A number preceded by one space (the common case inside an object entry).
  MessageBuffer& spaceNumber(double v) { return put(' ').putNumber(v); }
  MessageBuffer& spaceInt(long long v) { return put(' ').putInt(v); }

  // Writes v in "%g" form into out (at least 32 bytes) and returns the length.
  static std::size_t formatNumber(double v, char* out) {
    // Fast path: integral values of moderate size print as plain integers (and -0 as "-0").
    if (v == 0.0) {
      if (std::signbit(v)) {
        out[0] = '-';
        out[1] = '0';
        return 2;
      }
      out[0] = '0';
      return 1;
    }
    if (std::fabs(v) < 999999.5 && v == std::trunc(v)) {
      const auto r = std::to_chars(out, out + 32, static_cast<std::int64_t>(v));
      return static_cast<std::size_t>(r.ptr - out);
    }
    // std::to_chars with a precision is specified as printf's "%.6g" (exactly rounded, locale free).
    const auto r = std::to_chars(out, out + 32, v, std::chars_format::general, 6);
    return static_cast<std::size_t>(r.ptr - out);
  }

 private:
  std::string text_;
};

// The number as a string (for tests and rare callers).
inline std::string formatNumber(double v) {
  char buf[32];
  return std::string(buf, MessageBuffer::formatNumber(v, buf));
}

}  // namespace pg::server
