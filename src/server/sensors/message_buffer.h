#pragma once
// A growable text buffer for building sensor messages without per-call allocation. Numbers are written
// exactly as a C++ ostream with default settings writes them (printf "%g": 6 significant digits, no
// trailing zeros, "-0" for negative zero), which is what rcssserver clients expect byte for byte.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

namespace pg::server {

class MessageBuffer {
 public:
  MessageBuffer() { grow(4096); }
  MessageBuffer(const MessageBuffer&) = delete;
  MessageBuffer& operator=(const MessageBuffer&) = delete;

  void clear() { size_ = 0; }
  std::string_view view() const { return {data_.get(), size_}; }
  std::string str() const { return std::string(view()); }
  std::size_t size() const { return size_; }

  // Every put makes room first and then writes through a plain pointer: a sensor message is a few
  // hundred short pieces, and std::string's out-of-line append (and its terminator) cost more than
  // the bytes themselves.
  MessageBuffer& put(char c) {
    char* at = room(1);
    *at = c;
    size_ += 1;
    return *this;
  }
  MessageBuffer& put(std::string_view s) {
    char* at = room(s.size());
    std::memcpy(at, s.data(), s.size());
    size_ += s.size();
    return *this;
  }
  MessageBuffer& putInt(long long v) {
    char* at = room(kMaxNumberChars);
    size_ += static_cast<std::size_t>(std::to_chars(at, at + kMaxNumberChars, v).ptr - at);
    return *this;
  }
  // Default ostream formatting of a double.
  MessageBuffer& putNumber(double v) {
    char* at = room(kMaxNumberChars);
    size_ += formatNumber(v, at);
    return *this;
  }
  // A number preceded by one space (the common case inside an object entry).
  MessageBuffer& spaceNumber(double v) {
    char* at = room(kMaxNumberChars + 1);
    *at = ' ';
    size_ += 1 + formatNumber(v, at + 1);
    return *this;
  }
  MessageBuffer& spaceInt(long long v) {
    char* at = room(kMaxNumberChars + 1);
    *at = ' ';
    size_ += static_cast<std::size_t>(std::to_chars(at + 1, at + 1 + kMaxNumberChars, v).ptr - at);
    return *this;
  }

  // The most a number takes: formatNumber writes within it, a long long takes at most 20.
  static constexpr std::size_t kMaxNumberChars = 32;

  // Writes v in "%g" form into out (at least kMaxNumberChars bytes) and returns the length.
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
      const auto r = std::to_chars(out, out + kMaxNumberChars, static_cast<std::int64_t>(v));
      return static_cast<std::size_t>(r.ptr - out);
    }
    if (const std::size_t n = formatFixedSixDigits(v, out)) return n;
    // std::to_chars with a precision is specified as printf's "%.6g" (exactly rounded, locale free).
    const auto r = std::to_chars(out, out + kMaxNumberChars, v, std::chars_format::general, 6);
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
    p = std::to_chars(p, out + kMaxNumberChars, digits / unit).ptr;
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

 private:
  // Where the next n bytes go; grows the storage (rarely: it keeps its largest size) when needed.
  char* room(std::size_t n) {
    if (capacity_ - size_ < n) [[unlikely]] grow(n);
    return data_.get() + size_;
  }
  [[gnu::noinline]] void grow(std::size_t n) {
    const std::size_t capacity = std::max(2 * capacity_, size_ + n);
    auto data = std::make_unique_for_overwrite<char[]>(capacity);
    if (size_ > 0) std::memcpy(data.get(), data_.get(), size_);
    data_ = std::move(data);
    capacity_ = capacity;
  }

  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

// The number as a string (for tests and rare callers).
inline std::string formatNumber(double v) {
  char buf[MessageBuffer::kMaxNumberChars];
  return std::string(buf, MessageBuffer::formatNumber(v, buf));
}

}  // namespace pg::server
