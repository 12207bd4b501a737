// A one-pass reader for plain sense_body messages, the counterpart of see_scanner: it accepts only
// what parseSenseBody reads without complaint from the generic tree, gives exactly its BodySense, and
// declines everything else (strings, deeper nesting, unknown entries, any error), which then goes the
// generic way.
#include "worldmodel/body_scanner.h"

#include <array>
#include <cstdint>

#include "common/sexp/sexp_reader.h"
#include "worldmodel/wire_number.h"

namespace pg {
namespace {

constexpr std::array<std::uint8_t, 256> kCharClass = [] {
  std::array<std::uint8_t, 256> table{};
  for (const unsigned char c : {' ', '\t', '\n', '\r', '\f', '\v'}) table[c] = 1 | 2;
  for (const unsigned char c : {'(', ')', '"', '\0'}) table[c] = 2;
  return table;
}();

// One argument of an entry: an atom, or a list of atoms such as (target 0 0).
struct Arg {
  bool list = false;
  std::array<std::string_view, 4> words{};  // atom: words[0]; list: head and up to 3 values
  int count = 0;
};
struct Entry {
  std::string_view name;
  std::array<Arg, 5> args{};
  int count = 0;
};

class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}
  void skipSpace() {
    while (i_ < text_.size() && (kCharClass[static_cast<unsigned char>(text_[i_])] & 1)) ++i_;
  }
  bool take(char c) {
    skipSpace();
    if (i_ >= text_.size() || text_[i_] != c) return false;
    ++i_;
    return true;
  }
  bool atom(std::string_view& out) {
    skipSpace();
    const std::size_t start = i_;
    while (i_ < text_.size() && !(kCharClass[static_cast<unsigned char>(text_[i_])] & 2)) ++i_;
    out = text_.substr(start, i_ - start);
    return i_ > start;
  }
  bool atEnd() {
    skipSpace();
    return i_ >= text_.size();
  }

  // Fills `e` afresh; only the arguments it reads are reset (clearing a whole Entry for each of a
  // message's 16 entries was a seventh of the scan).
  bool entry(Entry& e) {
    e.count = 0;
    if (!take('(') || !atom(e.name)) return false;
    while (!take(')')) {
      if (e.count == static_cast<int>(e.args.size())) return false;
      Arg& a = e.args[static_cast<std::size_t>(e.count++)];
      a.list = false;
      a.count = 0;
      if (take('(')) {
        a.list = true;
        while (!take(')')) {
          if (a.count == static_cast<int>(a.words.size()) || !atom(a.words[static_cast<std::size_t>(a.count++)]))
            return false;
        }
        if (a.count == 0) return false;
      } else {
        if (!atom(a.words[0])) return false;
        a.count = 1;
      }
    }
    return true;
  }

 private:
  std::string_view text_;
  std::size_t i_ = 0;
};

bool number(std::string_view text, double& target) {
  const auto v = readWireNumber(text);
  if (!v) return false;
  target = *v;
  return true;
}
bool integer(std::string_view text, int& target) {
  const auto v = sexp::parseInt(text);
  if (!v) return false;
  target = static_cast<int>(*v);
  return true;
}
// The atom argument i (a list there, or none, fails as the generic reader's number/integer would).
bool atomArg(const Entry& e, int i, std::string_view& out) {
  if (i >= e.count || e.args[static_cast<std::size_t>(i)].list) return false;
  out = e.args[static_cast<std::size_t>(i)].words[0];
  return true;
}
bool numberArg(const Entry& e, int i, double& target) {
  std::string_view t;
  return atomArg(e, i, t) && number(t, target);
}
bool integerArg(const Entry& e, int i, int& target) {
  std::string_view t;
  return atomArg(e, i, t) && integer(t, target);
}
// (name N) sub-entries: the first list argument with that head gives the value; missing keeps it.
bool subInteger(const Entry& e, std::string_view name, int& target) {
  for (int i = 0; i < e.count; ++i) {
    const Arg& a = e.args[static_cast<std::size_t>(i)];
    if (a.list && a.words[0] == name) return a.count >= 2 && integer(a.words[1], target);
  }
  return true;
}

bool apply(const Entry& e, BodySense& out) {
  const std::string_view name = e.name;
  if (name == "view_mode") {
    std::string_view q, w;
    if (!atomArg(e, 0, q) || !atomArg(e, 1, w)) return false;
    if (q != "high" && q != "low") return false;
    out.high_quality = q == "high";
    if (w == "narrow") out.view_width = ViewWidth::Narrow;
    else if (w == "normal") out.view_width = ViewWidth::Normal;
    else if (w == "wide") out.view_width = ViewWidth::Wide;
    else return false;
    return true;
  }
  if (name == "stamina")
    return numberArg(e, 0, out.stamina) && numberArg(e, 1, out.effort) &&
           (e.count < 3 || numberArg(e, 2, out.capacity));
  if (name == "speed") return numberArg(e, 0, out.speed) && numberArg(e, 1, out.speed_dir);
  if (name == "head_angle") return numberArg(e, 0, out.head_angle);
  if (name == "kick") return integerArg(e, 0, out.kick_count);
  if (name == "dash") return integerArg(e, 0, out.dash_count);
  if (name == "turn") return integerArg(e, 0, out.turn_count);
  if (name == "say") return integerArg(e, 0, out.say_count);
  if (name == "turn_neck") return integerArg(e, 0, out.turn_neck_count);
  if (name == "catch") return integerArg(e, 0, out.catch_count);
  if (name == "move") return integerArg(e, 0, out.move_count);
  if (name == "change_view") return integerArg(e, 0, out.change_view_count);
  if (name == "change_focus") return integerArg(e, 0, out.change_focus_count);
  if (name == "arm") {
    for (int i = 0; i < e.count; ++i) {
      const Arg& a = e.args[static_cast<std::size_t>(i)];
      if (!a.list) return false;
      if (a.words[0] == "target" &&
          !(a.count >= 3 && number(a.words[1], out.arm_target_dist) && number(a.words[2], out.arm_target_dir)))
        return false;
    }
    return subInteger(e, "movable", out.arm_movable) && subInteger(e, "expires", out.arm_expires) &&
           subInteger(e, "count", out.pointto_count);
  }
  if (name == "focus") {
    for (int i = 0; i < e.count; ++i) {
      const Arg& a = e.args[static_cast<std::size_t>(i)];
      if (!a.list || a.words[0] != "target") continue;
      if (a.count < 2) return false;
      const std::string_view side = a.words[1];
      if (side == "none") continue;
      if (side.size() != 1 || !sideFromChar(side[0])) return false;
      out.attention_side = sideFromChar(side[0]);
      if (!(a.count >= 3 && integer(a.words[2], out.attention_unum))) return false;
    }
    return subInteger(e, "count", out.attention_count);
  }
  if (name == "tackle") return subInteger(e, "expires", out.tackle_expires) && subInteger(e, "count", out.tackle_count);
  if (name == "collision") {
    for (int i = 0; i < e.count; ++i) {
      const Arg& a = e.args[static_cast<std::size_t>(i)];
      if (!a.list && a.words[0] == "none") continue;
      const std::string_view what = a.words[0];
      if (what == "ball") out.collided_ball = true;
      else if (what == "player") out.collided_player = true;
      else if (what == "post") out.collided_post = true;
      else return false;
    }
    return true;
  }
  if (name == "foul") {
    for (int i = 0; i < e.count; ++i) {
      const Arg& a = e.args[static_cast<std::size_t>(i)];
      if (!a.list || a.words[0] != "card") continue;
      const std::string_view card = a.count >= 2 ? a.words[1] : std::string_view();
      if (card == "none") out.card = Card::None;
      else if (card == "yellow") out.card = Card::Yellow;
      else if (card == "red") out.card = Card::Red;
      else return false;
    }
    return subInteger(e, "charged", out.foul_charged);
  }
  if (name == "focus_point") return numberArg(e, 0, out.focus_dist) && numberArg(e, 1, out.focus_dir);
  return false;  // a newer entry: the generic reader ignores it, we leave it to it
}

}  // namespace

bool scanSenseBody(std::string_view text, BodySense& out) {
  Scanner in(text);
  std::string_view head, time;
  if (!in.take('(') || !in.atom(head) || head != "sense_body" || !in.atom(time)) return false;
  const auto t = sexp::parseInt(time);
  if (!t) return false;
  out = BodySense{};
  out.time = static_cast<int>(*t);
  Entry e;
  while (!in.take(')')) {
    if (!in.entry(e) || !apply(e, out)) return false;
  }
  return in.atEnd();
}

}  // namespace pg
