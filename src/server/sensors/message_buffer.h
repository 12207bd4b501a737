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
    if (const std::size_t n = formatFixedSixDigits(v, out)) return n;
    // std::to_chars with a precision is specified as printf's "%.6g" (exactly rounded, locale free).
    const auto r = std::to_chars(out, out + 32, v, std::chars_format::general, 6);
    return static_cast<std::size_t>(r.ptr - out);
  }

 private:
  // "%.6g" of a non-integral v with 1e-4 <= |v| < 1e5 (printed without exponent), or 0 when the
  // rounding to six significant digits is not clear-cut (then the exact std::to_chars decides).
  // v * 10^decimals is one correctly rounded product, off by less than 1e-9 from the exact value,
  // so whenever its fraction is farther than 1e-7 from one half, rounding it to the nearest
  // integer rounds the exact decimal value the same way. Sensor numbers (0.1-quantised distances,
  // direction changes) nearly always take this path, which is several times cheaper.
  static std::size_t formatFixedSixDigits(double v, char* out) {
    static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    const double a = std::fabs(v);
    if (!(a >= 1e-4 && a < 1e5)) return 0;
    int exponent = -4;  // decimal exponent of a: 10^exponent <= a (up to a last-bit tie, see below)
    while (exponent < 4 && a >= kPow10[exponent + 5] * 1e-4) ++exponent;
    // At an exact power of ten the exponent may be one off: one too high still rounds to the same
    // digits; one too low gives a seventh digit, caught by the range check below.
    const int decimals = 5 - exponent;
    const double scaled = a * kPow10[decimals];
    const double below = std::floor(scaled);
    if (std::fabs(scaled - below - 0.5) < 1e-7) return 0;
    const auto digits = static_cast<std::uint64_t>(scaled - below > 0.5 ? below + 1.0 : below);
    if (digits >= 1000000) return 0;
    char* p = out;
    if (v < 0) *p++ = '-';
    const auto unit = static_cast<std::uint64_t>(kPow10[decimals]);
    p = std::to_chars(p, out + 32, digits / unit).ptr;
    std::uint64_t fraction = digits % unit;
    if (fraction == 0) return static_cast<std::size_t>(p - out);
    int shown = decimals;
    while (fraction % 10 == 0) {
      fraction /= 10;
      --shown;
    }
    *p++ = '.';
    for (int i = shown - 1; i >= 0; --i) {
      p[i] = static_cast<char>('0' + fraction % 10);
      fraction /= 10;
    }
    return static_cast<std::size_t>(p + shown - out);
  }

 public:

 private:
  std::string text_;
};

// The number as a string (for tests and rare callers).
inline std::string formatNumber(double v) {
  char buf[32];
  return std::string(buf, MessageBuffer::formatNumber(v, buf));
}

}  // namespace pg::server
