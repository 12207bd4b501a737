#include "server/core/command_parser.h"

#include <array>
#include <optional>

#include "server/core/command_lexer.h"

namespace pg::server {
namespace {

// Words the lexer of the real server turns into keyword tokens: they never count as a free string
// (team name) argument.
constexpr std::string_view kKeywords[] = {
    "dash", "turn", "turn_neck", "change_focus", "kick", "long_kick", "catch", "say", "sense_body", "score",
    "move", "change_view", "compression", "bye", "done", "pointto", "attentionto", "tackle", "clang", "ear",
    "synch_see", "gaussian_see", "narrow", "normal", "wide", "low", "high", "on", "off", "our", "opp", "left",
    "right", "l", "r", "partial", "complete", "p", "c", "ver", "true", "false"};

PlayerCommand command(CommandKind kind) {
  PlayerCommand c;
  c.kind = kind;
  return c;
}

bool isKeyword(std::string_view word) {
  for (std::string_view k : kKeywords)
    if (k == word) return true;
  return false;
}

class Parser {
 public:
  Parser(std::string_view text, const CommandSink& sink) : lexer_(text), sink_(sink) { advance(); }

  bool parseAll() {
    int count = 0;
    while (current_.kind != TokenKind::End) {
      if (!parseCommand()) return false;
      ++count;
    }
    return count > 0;
  }

 private:
  void advance() { current_ = lexer_.next(); }
  bool accept(TokenKind kind) {
    if (current_.kind != kind) return false;
    advance();
    return true;
  }
  bool acceptWord(std::string_view word) {
    if (current_.kind != TokenKind::Identifier || current_.text != word) return false;
    advance();
    return true;
  }
  bool isWord(std::string_view word) const { return current_.kind == TokenKind::Identifier && current_.text == word; }
  std::optional<double> number() {
    if (current_.kind != TokenKind::Int && current_.kind != TokenKind::Real) return std::nullopt;
    const double v = current_.real;
    advance();
    return v;
  }
  std::optional<int> integer() {
    if (current_.kind != TokenKind::Int) return std::nullopt;
    const auto v = static_cast<int>(current_.integer);
    advance();
    return v;
  }
  void emit(const PlayerCommand& c) { sink_(c); }

  bool parseCommand();
  bool parseDash();
  bool parseLeg(CommandKind kind);
  bool parseNumbers(CommandKind kind, int count);
  bool parseSay();
  bool parseChangeView();
  bool parsePointTo();
  bool parseAttentionTo();
  bool parseTackle();
  bool parseClang();
  bool parseEar();
  std::optional<TeamRef> teamSide();

  CommandLexer lexer_;
  const CommandSink& sink_;
  Token current_;
};

bool Parser::parseCommand() {
  if (current_.kind == TokenKind::UnquotedSay) {
    PlayerCommand c = command(CommandKind::Say);
    c.text = std::string(current_.text);
    advance();
    emit(c);
    return true;
  }
  if (!accept(TokenKind::LeftParen)) return false;
  if (current_.kind != TokenKind::Identifier) return false;
  const std::string_view name = current_.text;
  advance();
  auto simple = [&](CommandKind kind) {
    if (!accept(TokenKind::RightParen)) return false;
    emit(command(kind));
    return true;
  };
  if (name == "dash") return parseDash();
  if (name == "turn") return parseNumbers(CommandKind::Turn, 1);
  if (name == "turn_neck") return parseNumbers(CommandKind::TurnNeck, 1);
  if (name == "change_focus") return parseNumbers(CommandKind::ChangeFocus, 2);
  if (name == "kick") return parseNumbers(CommandKind::Kick, 2);
  if (name == "long_kick") return parseNumbers(CommandKind::LongKick, 2);
  if (name == "catch") return parseNumbers(CommandKind::Catch, 1);
  if (name == "move") return parseNumbers(CommandKind::Move, 2);
  if (name == "say") return parseSay();
  if (name == "sense_body") return simple(CommandKind::SenseBody);
  if (name == "score") return simple(CommandKind::Score);
  if (name == "bye") return simple(CommandKind::Bye);
  if (name == "done") return simple(CommandKind::Done);
  if (name == "synch_see") return simple(CommandKind::SynchSee);
  if (name == "gaussian_see") return simple(CommandKind::GaussianSee);
  if (name == "change_view") return parseChangeView();
  if (name == "compression") {
    PlayerCommand c = command(CommandKind::Compression);
    const auto level = integer();
    if (!level || !accept(TokenKind::RightParen)) return false;
    c.i = *level;
    emit(c);
    return true;
  }
  if (name == "pointto") return parsePointTo();
  if (name == "attentionto") return parseAttentionTo();
  if (name == "tackle") return parseTackle();
  if (name == "clang") return parseClang();
  if (name == "ear") return parseEar();
  return false;
}

bool Parser::parseNumbers(CommandKind kind, int count) {
  PlayerCommand c = command(kind);
  const auto first = number();
  if (!first) return false;
  c.a = *first;
  if (count == 2) {
    const auto second = number();
    if (!second) return false;
    c.b = *second;
    c.has_b = true;
  }
  if (!accept(TokenKind::RightParen)) return false;
  emit(c);
  return true;
}

bool Parser::parseDash() {
  if (current_.kind == TokenKind::LeftParen) {
    // Split dash: each leg takes effect as soon as its own list closes.
    advance();
    const bool left_first = isWord("l") || isWord("left");
    if (!parseLeg(left_first ? CommandKind::DashLeftLeg : CommandKind::DashRightLeg)) return false;
    if (current_.kind == TokenKind::LeftParen) {
      advance();
      if (!parseLeg(left_first ? CommandKind::DashRightLeg : CommandKind::DashLeftLeg)) return false;
    }
    return accept(TokenKind::RightParen);
  }
  PlayerCommand c = command(CommandKind::Dash);
  const auto power = number();
  if (!power) return false;
  c.a = *power;
  if (const auto dir = number()) {
    c.b = *dir;
    c.has_b = true;
  }
  if (!accept(TokenKind::RightParen)) return false;
  emit(c);
  return true;
}

// After the leg's '(' : `l|left POWER DIR )` or `r|right POWER DIR )`.
bool Parser::parseLeg(CommandKind kind) {
  const bool want_left = kind == CommandKind::DashLeftLeg;
  if (!(want_left ? (acceptWord("l") || acceptWord("left")) : (acceptWord("r") || acceptWord("right")))) return false;
  return parseNumbers(kind, 2);
}

bool Parser::parseSay() {
  PlayerCommand c = command(CommandKind::Say);
  // The lexer yields a quoted string or a bare identifier as the message token.
  if (current_.kind == TokenKind::Quoted) {
    c.text = std::string(current_.text);
  } else if (current_.kind == TokenKind::Identifier && !isKeyword(current_.text)) {
    c.text = std::string(current_.text);
  } else {
    return false;
  }
  advance();
  if (!accept(TokenKind::RightParen)) return false;
  emit(c);
  return true;
}

bool Parser::parseChangeView() {
  PlayerCommand c = command(CommandKind::ChangeView);
  if (acceptWord("narrow")) c.view_width = 0;
  else if (acceptWord("normal")) c.view_width = 1;
  else if (acceptWord("wide")) c.view_width = 2;
  else return false;
  if (acceptWord("high")) c.quality = ViewQuality::High;
  else if (acceptWord("low")) c.quality = ViewQuality::Low;
  if (!accept(TokenKind::RightParen)) return false;
  emit(c);
  return true;
}

bool Parser::parsePointTo() {
  if (acceptWord("off")) {
    if (!accept(TokenKind::RightParen)) return false;
    emit(command(CommandKind::PointToOff));
    return true;
  }
  return parseNumbers(CommandKind::PointTo, 2);
}

std::optional<TeamRef> Parser::teamSide() {
  if (acceptWord("our")) return TeamRef::Our;
  if (acceptWord("opp")) return TeamRef::Opp;
  if (acceptWord("l") || acceptWord("left")) return TeamRef::Left;
  if (acceptWord("r") || acceptWord("right")) return TeamRef::Right;
  return std::nullopt;
}

bool Parser::parseAttentionTo() {
  if (acceptWord("off")) {
    if (!accept(TokenKind::RightParen)) return false;
    emit(command(CommandKind::AttentionToOff));
    return true;
  }
  PlayerCommand c = command(CommandKind::AttentionTo);
  if (const auto side = teamSide()) {
    c.team = *side;
  } else if ((current_.kind == TokenKind::Identifier && !isKeyword(current_.text)) ||
             current_.kind == TokenKind::Quoted) {
    c.team = TeamRef::Named;
    c.text = std::string(current_.text);
    advance();
  } else {
    return false;
  }
  const auto unum = integer();
  if (!unum || !accept(TokenKind::RightParen)) return false;
  c.i = *unum;
  emit(c);
  return true;
}

bool Parser::parseTackle() {
  PlayerCommand c = command(CommandKind::Tackle);
  const auto power = number();
  if (!power) return false;
  c.a = *power;
  if (acceptWord("on") || acceptWord("true")) {
    c.flag = true;
    c.has_flag = true;
  } else if (acceptWord("off") || acceptWord("false")) {
    c.has_flag = true;
  }
  if (!accept(TokenKind::RightParen)) return false;
  emit(c);
  return true;
}

bool Parser::parseClang() {
  PlayerCommand c = command(CommandKind::Clang);
  if (!accept(TokenKind::LeftParen) || !acceptWord("ver")) return false;
  const auto lo = integer();
  const auto hi = integer();
  if (!lo || !hi || !accept(TokenKind::RightParen) || !accept(TokenKind::RightParen)) return false;
  c.i = *lo;
  c.j = *hi;
  emit(c);
  return true;
}

bool Parser::parseEar() {
  PlayerCommand c = command(CommandKind::Ear);
  if (!accept(TokenKind::LeftParen)) return false;
  if (acceptWord("on")) c.flag = true;
  else if (!acceptWord("off")) return false;
  if (const auto side = teamSide()) {
    c.team = *side;
  } else if ((current_.kind == TokenKind::Identifier && !isKeyword(current_.text)) ||
             current_.kind == TokenKind::Quoted) {
    c.team = TeamRef::Named;
    c.text = std::string(current_.text);
    advance();
  }
  if (acceptWord("partial") || acceptWord("p")) c.ear_mode = EarMode::Partial;
  else if (acceptWord("complete") || acceptWord("c")) c.ear_mode = EarMode::Complete;
  if (!accept(TokenKind::RightParen) || !accept(TokenKind::RightParen)) return false;
  emit(c);
  return true;
}

}  // namespace

bool parsePlayerCommands(std::string_view datagram, const CommandSink& sink) {
  Parser parser(datagram, sink);
  return parser.parseAll();
}

}  // namespace pg::server
