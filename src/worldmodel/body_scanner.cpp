// A one-pass reader for plain sense_body messages, the counterpart of see_scanner: it accepts only
// what parseSenseBody reads without complaint from the generic tree, gives exactly its BodySense, and
// declines everything else (strings, deeper nesting, unknown entries, any error), which then goes the
// generic way.
//
// It reads in one of two ways, each one pass. A message in the exact layout that rcssserver 19 and
// our server print (one space between tokens, the entries in their order, "(collision none)" or the
// server's collision lists) is matched fragment by fragment against that layout, its values read as
// it goes; that is the usual case and a quarter of the work. Anything else (other spacing, another
// protocol version, an overlong integer) goes to the entry-by-entry reader, which takes the known
// entries in any order and spacing.
#include "worldmodel/body_scanner.h"

#include <array>
#include <cstdint>
#include <cstring>

#include "common/sexp/sexp_reader.h"
#include "worldmodel/wire_number.h"

namespace pg {
namespace {

// ---- The fast path: the protocol-19 layout, fragment by fragment ---------------------------------

template <class Word>
bool sameWord(const char* a, const char* b) {
  Word x, y;
  std::memcpy(&x, a, sizeof x);
  std::memcpy(&y, b, sizeof y);
  return x == y;
}

// Equal to memcmp(text, fragment, N) == 0, for the constant lengths of the layout's fragments, as a
// few word compares: GCC calls memcmp for most of these lengths, which cost more than the reading.
template <std::size_t N>
bool sameBytes(const char* text, const char* fragment) {
  if constexpr (N >= 8) {
    for (std::size_t at = 0; at + 8 <= N; at += 8)
      if (!sameWord<std::uint64_t>(text + at, fragment + at)) return false;
    return N % 8 == 0 || sameWord<std::uint64_t>(text + N - 8, fragment + N - 8);  // the tail, overlapping
  } else if constexpr (N >= 4) {
    return sameWord<std::uint32_t>(text, fragment) && sameWord<std::uint32_t>(text + N - 4, fragment + N - 4);
  } else if constexpr (N >= 2) {
    return sameWord<std::uint16_t>(text, fragment) && sameWord<std::uint16_t>(text + N - 2, fragment + N - 2);
  } else {
    return N == 0 || text[0] == fragment[0];
  }
}

// A position in the text with readers for the layout's pieces. Each reader either consumes its piece
// and returns true, or returns false (the message then leaves the fast path), so a layout is a chain
// of &&. An integer need not check where its atom ends: the fragment after it starts with ' ' or ')',
// and fails when the atom goes on. (A number does check, to hand unusual atoms to readWireNumber.)
//
// The text must end in ')'. The value readers then need no end checks: a value never starts at the
// end (it follows a ' ' or a '-', neither of which is the last character), and their loops over
// digits or atom characters stop at that ')' at the latest.
class Layout {
 public:
  explicit Layout(std::string_view text) : at_(text.data()), end_(text.data() + text.size()) {}

  template <std::size_t N>
  bool literal(const char (&fragment)[N]) {  // N counts the terminating NUL
    constexpr std::size_t length = N - 1;
    if (static_cast<std::size_t>(end_ - at_) < length || !sameBytes<length>(at_, fragment)) return false;
    at_ += length;
    return true;
  }
  bool take(char c) {
    if (at_ == end_ || *at_ != c) return false;
    ++at_;
    return true;
  }
  bool atEnd() const { return at_ == end_; }

  // What sexp::parseInt and a cast to int give, for '-'? and 1 to 9 digits; longer atoms (which
  // could overflow int or long long) and a '+' leave the fast path.
  bool integer(int& target) {
    const char* p = at_;  // a local: stores through a char pointer could otherwise change at_
    const bool negative = *p == '-';
    p += negative;
    std::uint64_t value = 0;
    const int digits = readWireDigits(p, value);
    if (digits == 0 || digits > 9) return false;
    at_ = p;
    target = negative ? -static_cast<int>(value) : static_cast<int>(value);
    return true;
  }

  // What readWireNumber gives for the atom here: plain decimals computed in this pass by the same
  // plainDecimal, anything else (an exponent, 16 or more digits, not a number) by readWireNumber.
  bool number(double& target) {
    const char* end = readPlainDecimal(at_, target);
    if (end == nullptr) return unusualNumber(target);
    at_ = end;
    return true;
  }

 private:
  // Out of line and cold, so that the usual path of number() stays small enough to inline.
  [[gnu::cold]] bool unusualNumber(double& target) {
    const char* p = at_;
    while (!endsWireAtom(*p)) ++p;
    const auto v = readWireNumber(std::string_view(at_, static_cast<std::size_t>(p - at_)));
    if (!v) return false;
    at_ = p;
    target = *v;
    return true;
  }

  const char* at_;
  const char* end_;
};

// " (view_mode high normal)"
bool viewMode(Layout& in, BodySense& out) {
  if (!in.literal(" (view_mode ")) return false;
  if (in.literal("high ")) out.high_quality = true;
  else if (in.literal("low ")) out.high_quality = false;
  else return false;
  if (in.literal("normal)")) out.view_width = ViewWidth::Normal;
  else if (in.literal("wide)")) out.view_width = ViewWidth::Wide;
  else if (in.literal("narrow)")) out.view_width = ViewWidth::Narrow;
  else return false;
  return true;
}

// " (stamina 7462.83 0.993166 114877) (speed 0.03 -69) (head_angle 1)"
bool motion(Layout& in, BodySense& out) {
  return in.literal(" (stamina ") && in.number(out.stamina) && in.take(' ') && in.number(out.effort) &&
         in.take(' ') && in.number(out.capacity) &&
         in.literal(") (speed ") && in.number(out.speed) && in.take(' ') && in.number(out.speed_dir) &&
         in.literal(") (head_angle ") && in.number(out.head_angle) && in.take(')');
}

// " (kick 0) (dash 261) ... (change_focus 0)"
bool counts(Layout& in, BodySense& out) {
  return in.literal(" (kick ") && in.integer(out.kick_count) && in.literal(") (dash ") && in.integer(out.dash_count) &&
         in.literal(") (turn ") && in.integer(out.turn_count) && in.literal(") (say ") && in.integer(out.say_count) &&
         in.literal(") (turn_neck ") && in.integer(out.turn_neck_count) &&
         in.literal(") (catch ") && in.integer(out.catch_count) && in.literal(") (move ") && in.integer(out.move_count) &&
         in.literal(") (change_view ") && in.integer(out.change_view_count) &&
         in.literal(") (change_focus ") && in.integer(out.change_focus_count) && in.take(')');
}

// " (arm (movable 0) (expires 0) (target 0 0) (count 0))"
bool arm(Layout& in, BodySense& out) {
  return in.literal(" (arm (movable ") && in.integer(out.arm_movable) &&
         in.literal(") (expires ") && in.integer(out.arm_expires) &&
         in.literal(") (target ") && in.number(out.arm_target_dist) && in.take(' ') && in.number(out.arm_target_dir) &&
         in.literal(") (count ") && in.integer(out.pointto_count) && in.literal("))");
}

// " (focus (target none) (count 0))" or " (focus (target l 3) (count 2))"
bool focus(Layout& in, BodySense& out) {
  if (!in.literal(" (focus (target ")) return false;
  if (!in.literal("none")) {
    if (in.literal("l ")) out.attention_side = Side::Left;
    else if (in.literal("r ")) out.attention_side = Side::Right;
    else return false;
    if (!in.integer(out.attention_unum)) return false;
  }
  return in.literal(") (count ") && in.integer(out.attention_count) && in.literal("))");
}

// " (tackle (expires 0) (count 0))"
bool tackle(Layout& in, BodySense& out) {
  return in.literal(" (tackle (expires ") && in.integer(out.tackle_expires) &&
         in.literal(") (count ") && in.integer(out.tackle_count) && in.literal("))");
}

// " (collision none)", or some of " (ball)", " (player)", " (post)" in the server's order.
bool collision(Layout& in, BodySense& out) {
  if (!in.literal(" (collision")) return false;
  if (in.literal(" none)")) return true;
  out.collided_ball = in.literal(" (ball)");
  out.collided_player = in.literal(" (player)");
  out.collided_post = in.literal(" (post)");
  return in.take(')');
}

// " (foul (charged 0) (card none))"
bool foul(Layout& in, BodySense& out) {
  if (!in.literal(" (foul (charged ") || !in.integer(out.foul_charged) || !in.literal(") (card ")) return false;
  if (in.literal("none))")) out.card = Card::None;
  else if (in.literal("yellow))")) out.card = Card::Yellow;
  else if (in.literal("red))")) out.card = Card::Red;
  else return false;
  return true;
}

// " (focus_point 0 0)"
bool focusPoint(Layout& in, BodySense& out) {
  return in.literal(" (focus_point ") && in.number(out.focus_dist) && in.take(' ') && in.number(out.focus_dir) &&
         in.take(')');
}

// ---- The entry-by-entry reader -------------------------------------------------------------------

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
    while (i_ < text_.size() && isWireSpace(text_[i_])) ++i_;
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
    while (i_ < text_.size() && !endsWireAtom(text_[i_])) ++i_;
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

bool scanSenseBodyLayout(std::string_view text, BodySense& out) {
  if (!text.ends_with(')')) return false;  // what Layout requires
  Layout in(text);
  out = BodySense{};
  return in.literal("(sense_body ") && in.integer(out.time) && viewMode(in, out) && motion(in, out) &&
         counts(in, out) && arm(in, out) && focus(in, out) && tackle(in, out) && collision(in, out) &&
         foul(in, out) && focusPoint(in, out) && in.take(')') && in.atEnd();
}

bool scanSenseBodyEntries(std::string_view text, BodySense& out) {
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

bool scanSenseBody(std::string_view text, BodySense& out) {
  return scanSenseBodyLayout(text, out) || scanSenseBodyEntries(text, out);
}

}  // namespace pg
