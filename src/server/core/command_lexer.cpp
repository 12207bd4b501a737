#include "server/core/command_lexer.h"

#include <cctype>
#include <cmath>
#include <charconv>
#include <cstdlib>
#include <string>

namespace pg::server {
namespace {

bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::size_t digitsFrom(std::string_view s, std::size_t i) {
  std::size_t n = 0;
  while (i + n < s.size() && isDigit(s[i + n])) ++n;
  return n;
}

// Length of the longest INT / REAL / EXP match at `i` (0 if none); `is_real` tells which kind.
std::size_t numberLength(std::string_view s, std::size_t i, bool& is_real) {
  std::size_t p = i;
  if (p < s.size() && (s[p] == '+' || s[p] == '-')) ++p;
  const std::size_t int_digits = digitsFrom(s, p);
  std::size_t end = 0;
  is_real = false;
  if (int_digits > 0) end = p + int_digits;  // INT
  // REAL: [sign] digits? '.' digits (at least one digit after the point)
  std::size_t q = p + int_digits;
  if (q < s.size() && s[q] == '.') {
    const std::size_t frac = digitsFrom(s, q + 1);
    if (frac > 0) {
      end = q + 1 + frac;
      is_real = true;
    }
  }
  if (end == 0) return 0;
  // EXP: (REAL|INT) [eE] INT
  if (end < s.size() && (s[end] == 'e' || s[end] == 'E')) {
    std::size_t r = end + 1;
    if (r < s.size() && (s[r] == '+' || s[r] == '-')) ++r;
    const std::size_t exp_digits = digitsFrom(s, r);
    if (exp_digits > 0) {
      end = r + exp_digits;
      is_real = true;
    }
  }
  return end - i;
}

}  // namespace

bool isSayChar(char c) {
  if (std::isalnum(static_cast<unsigned char>(c))) return true;
  switch (c) {
    case '(': case ')': case '.': case '+': case '-': case '*': case '/': case '?': case '<': case '>':
    case '_': case ' ':
      return true;
    default:
      return false;
  }
}

CommandLexer::CommandLexer(std::string_view text) : text_(text) {
  // The server reads the datagram as a C string: everything after a NUL is ignored.
  if (const auto nul = text_.find('\0'); nul != std::string_view::npos) text_ = text_.substr(0, nul);
}

Token CommandLexer::next() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n')) ++pos_;
  if (pos_ >= text_.size()) return {TokenKind::End, {}};
  const char c = text_[pos_];
  if (c == '(') {
    // `(say TEXT)`: the longest run of say characters ending in ')'.
    if (text_.substr(pos_, 5) == "(say ") {
      std::size_t last_close = std::string_view::npos;
      for (std::size_t i = pos_ + 5; i < text_.size() && isSayChar(text_[i]); ++i)
        if (text_[i] == ')' && i > pos_ + 5) last_close = i;
      if (last_close != std::string_view::npos) {
        Token t{TokenKind::UnquotedSay, text_.substr(pos_ + 5, last_close - pos_ - 5)};
        pos_ = last_close + 1;
        return t;
      }
    }
    ++pos_;
    return {TokenKind::LeftParen, text_.substr(pos_ - 1, 1)};
  }
  if (c == ')') {
    ++pos_;
    return {TokenKind::RightParen, text_.substr(pos_ - 1, 1)};
  }
  if (c == '"') {
    std::size_t i = pos_ + 1;
    while (i < text_.size() && text_[i] != '"' && isSayChar(text_[i])) ++i;
    if (i < text_.size() && text_[i] == '"' && i > pos_ + 1) {
      Token t{TokenKind::Quoted, text_.substr(pos_ + 1, i - pos_ - 1)};
      pos_ = i + 1;
      return t;
    }
    ++pos_;
    return {TokenKind::Error, text_.substr(pos_ - 1, 1)};
  }
  return lexNumberOrIdentifier();
}

Token CommandLexer::lexNumberOrIdentifier() {
  bool is_real = false;
  const std::size_t num_len = numberLength(text_, pos_, is_real);
  std::size_t ident_len = 0;
  while (pos_ + ident_len < text_.size() && isIdentChar(text_[pos_ + ident_len])) ++ident_len;
  // Longest match wins; on a tie the number rules come first (as in the server's lexer).
  if (num_len > 0 && num_len >= ident_len) {
    const std::string number(text_.substr(pos_, num_len));
    Token t{is_real ? TokenKind::Real : TokenKind::Int, text_.substr(pos_, num_len)};
    t.real = std::strtod(number.c_str(), nullptr);
    if (!is_real) {
      t.integer = std::strtoll(number.c_str(), nullptr, 10);
      t.real = static_cast<double>(t.integer);
    }
    pos_ += num_len;
    // Deviation from the real server: a number that overflows to infinity (`1e999`) is refused
    // instead of poisoning positions with inf/NaN.
    if (!std::isfinite(t.real)) t.kind = TokenKind::Error;
    return t;
  }
  if (ident_len > 0) {
    Token t{TokenKind::Identifier, text_.substr(pos_, ident_len)};
    pos_ += ident_len;
    return t;
  }
  ++pos_;
  return {TokenKind::Error, text_.substr(pos_ - 1, 1)};
}

}  // namespace pg::server
