#pragma once
// Reading the numbers of sensor messages: sexp::parseDouble's result, faster for the usual forms.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "common/sexp/sexp_reader.h"

namespace pg {

// The value of a plain decimal of at most 15 digits ("-12", "23.4", "0.05"), `fraction` of them after
// the point, computed as mantissa / 10^fraction. That is what from_chars gives: both operands are
// exactly representable doubles and the division rounds correctly. Shared by readWireNumber and the
// sense_body and see scanners, which gather the digits themselves.
inline double plainDecimal(std::uint64_t mantissa, int fraction, bool negative) {
  static constexpr std::array<double, 16> kPow10{1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  // Through int64: the same exact value (below 10^15), and a cheaper conversion than from uint64.
  const double whole = static_cast<double>(static_cast<std::int64_t>(mantissa));
  const double value = whole / kPow10[static_cast<std::size_t>(fraction)];
  return negative ? -value : value;
}

// Character classes of the generic reader (sexp_reader.cpp) as a table, for the one-pass scanners:
// 1 space, 2 ends an atom, 4 ends a sequence of atoms (ends an atom and is no space).
inline constexpr std::array<std::uint8_t, 256> kWireCharClass = [] {
  std::array<std::uint8_t, 256> table{};
  for (const unsigned char c : {' ', '\t', '\n', '\r', '\f', '\v'}) table[c] = 1 | 2;
  for (const unsigned char c : {'(', ')', '"', '\0'}) table[c] = 2 | 4;
  return table;
}();
inline bool isWireSpace(char c) { return (kWireCharClass[static_cast<unsigned char>(c)] & 1) != 0; }
inline bool endsWireAtom(char c) { return (kWireCharClass[static_cast<unsigned char>(c)] & 2) != 0; }
inline bool endsWireAtoms(char c) { return (kWireCharClass[static_cast<unsigned char>(c)] & 4) != 0; }

// Appends the digits at p to value and moves p past them; returns how many there were. The text must
// hold a non-digit after p (the scanners' texts end in ')'): the loop has no end check. An overlong
// run wraps harmlessly before the caller declines it.
inline int readWireDigits(const char*& p, std::uint64_t& value) {
  const char* const first = p;
  for (std::uint64_t digit; (digit = static_cast<unsigned char>(*p) - std::uint64_t{'0'}) <= 9; ++p)
    value = value * 10 + digit;
  return static_cast<int>(p - first);
}

// The plain decimal atom at p ("-12", "23.4", "0.05", at most 15 digits) read in one pass: its end,
// with its value (exactly readWireNumber's) in `value`; nullptr for any other atom (an exponent, more
// digits, not a number), which the caller then reads whole.
inline const char* readPlainDecimal(const char* p, double& value) {
  const bool negative = *p == '-';
  p += negative;
  std::uint64_t mantissa = 0;
  int digits = readWireDigits(p, mantissa), fraction = 0;
  if (*p == '.') {
    ++p;
    fraction = readWireDigits(p, mantissa);
    digits += fraction;
  }
  if (digits == 0 || digits > 15 || !endsWireAtom(*p)) return nullptr;
  value = plainDecimal(mantissa, fraction, negative);
  return p;
}

// Exactly sexp::parseDouble(text): plain decimals of at most 15 digits by plainDecimal, everything
// else by sexp::parseDouble.
inline std::optional<double> readWireNumber(std::string_view text) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  const bool negative = n > 0 && text[0] == '-';
  if (negative) ++i;
  std::uint64_t mantissa = 0;
  int digits = 0, fraction = 0;
  bool point = false;
  for (; i < n; ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      ++digits;
      if (point) ++fraction;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      return sexp::parseDouble(text);  // an exponent, or not a number at all
    }
  }
  if (digits == 0 || digits > 15) return sexp::parseDouble(text);
  return plainDecimal(mantissa, fraction, negative);
}

}  // namespace pg
