#pragma once
// Tokeniser for player command datagrams, with the token rules of rcssserver's command lexer:
// integers (`10`, `-3`, `+4`), reals with digits after the point (`.5`, `-3.5`), exponent forms
// (`1e2`, `2.5E-3`), identifiers `[-_a-zA-Z0-9]+`, quoted strings of the say alphabet, and the
// unquoted say form `(say TEXT)`, which greedily extends to the last `)` of the say alphabet (so
// `(say hi)(done)` is one say of "hi)(done"). Anything else (`5.` leaves a lone `.`) is an error token.
#include <string_view>

namespace pg::server {

enum class TokenKind { LeftParen, RightParen, Int, Real, Identifier, Quoted, UnquotedSay, Error, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;  // Quoted: without quotes; UnquotedSay: the message
  double real = 0.0;      // Int and Real
  long long integer = 0;  // Int
};

class CommandLexer {
 public:
  explicit CommandLexer(std::string_view text);
  Token next();

 private:
  Token lexNumberOrIdentifier();
  std::string_view text_;
  std::size_t pos_ = 0;
};

// True for the characters allowed in say messages.
bool isSayChar(char c);

}  // namespace pg::server
