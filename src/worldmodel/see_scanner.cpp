// A one-pass reader for the plain see messages the server sends, straight from the text: building the
// generic S-expression tree first cost a player more than everything else it does with a see.
// It accepts only what the generic reader (parseSee on a sexp::Document) reads without complaint,
// gives exactly the same VisualObservation, and declines everything else (unusual forms and all
// errors), which then goes the generic way, with its error messages.
#include "worldmodel/see_scanner.h"

#include <array>
#include <cstdint>

#include "common/field/landmarks.h"
#include "common/sexp/sexp_reader.h"
#include "worldmodel/wire_number.h"

namespace pg {
namespace {

// Character classes as the generic reader has them (sexp_reader.cpp), as a table: 1 space, 2 ends an atom.
constexpr std::array<std::uint8_t, 256> kCharClass = [] {
  std::array<std::uint8_t, 256> table{};
  for (const unsigned char c : {' ', '\t', '\n', '\r', '\f', '\v'}) table[c] = 1 | 2;
  for (const unsigned char c : {'(', ')', '"', '\0'}) table[c] = 2;
  return table;
}();
bool isSpace(char c) { return (kCharClass[static_cast<unsigned char>(c)] & 1) != 0; }
bool endsAtom(char c) { return (kCharClass[static_cast<unsigned char>(c)] & 2) != 0; }

class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  void skipSpace() {
    while (i_ < text_.size() && isSpace(text_[i_])) ++i_;
  }
  bool atEnd() const { return i_ >= text_.size(); }
  char peek() const { return text_[i_]; }
  bool take(char c) {
    skipSpace();
    if (atEnd() || text_[i_] != c) return false;
    ++i_;
    return true;
  }
  // The next token when it is an atom (at least one character) or a string; false for anything else.
  bool word(std::string_view& out, bool& is_string) {
    skipSpace();
    if (atEnd()) return false;
    const char c = text_[i_];
    if (c == '(' || c == ')' || c == '\0') return false;
    if (c == '"') {
      const std::size_t close = text_.find('"', i_ + 1);
      if (close == std::string_view::npos) return false;
      out = text_.substr(i_ + 1, close - i_ - 1);
      is_string = true;
      i_ = close + 1;
      return true;
    }
    const std::size_t start = i_;
    while (i_ < text_.size() && !endsAtom(text_[i_])) ++i_;
    out = text_.substr(start, i_ - start);
    is_string = false;
    return true;
  }

 private:
  std::string_view text_;
  std::size_t i_ = 0;
};

struct Word {
  std::string_view text;
  bool is_string = false;
};

// Name parts and values of one object, as the generic reader would see them.
struct Object {
  std::array<Word, 8> name{};
  int name_count = 0;
  std::array<double, 8> number{};
  int count = 0;
  bool tackling = false;
  bool kicked = false;
};

// Fills `o` afresh; the parts it does not read keep old values, which nothing reads past the counts
// (clearing a whole Object for each of a see's 40-odd objects cost a twentieth of the scan).
bool readObject(Scanner& in, Object& o) {
  o.name_count = 0;
  o.count = 0;
  o.tackling = false;
  o.kicked = false;
  if (!in.take('(') || !in.take('(')) return false;
  while (!in.take(')')) {
    if (o.name_count == static_cast<int>(o.name.size())) return false;
    Word& w = o.name[static_cast<std::size_t>(o.name_count++)];
    if (!in.word(w.text, w.is_string)) return false;
  }
  if (o.name_count == 0 || o.name[0].is_string) return false;
  while (!in.take(')')) {
    Word w;
    if (!in.word(w.text, w.is_string) || w.is_string) return false;
    if (const auto d = readWireNumber(w.text)) {
      if (o.count == static_cast<int>(o.number.size())) return false;
      o.number[static_cast<std::size_t>(o.count++)] = *d;
    } else if (w.text == "t") {
      o.tackling = true;
    } else if (w.text == "k") {
      o.kicked = true;
    } else {
      return false;
    }
  }
  return o.count >= 1;
}

void distDir(const Object& o, double& dist, double& dir) {
  if (o.count == 1) {
    dist = -1.0;
    dir = o.number[0];
  } else {
    dist = o.number[0];
    dir = o.number[1];
  }
}

bool addPlayer(const Object& o, bool close, VisualObservation& out) {
  SeenPlayer p;
  p.close_form = close;
  if (o.name_count >= 2) {
    p.team = std::string(o.name[1].text);
    if (o.name_count >= 3) {
      if (o.name[2].is_string) return false;
      const auto u = sexp::parseInt(o.name[2].text);
      if (!u || *u < 1 || *u > 11) return false;
      p.unum = static_cast<int>(*u);
      if (o.name_count >= 4) {
        if (o.name[3].text != "goalie") return false;
        p.goalie = true;
      }
    }
  }
  distDir(o, p.dist, p.dir);
  p.tackling = o.tackling;
  p.kicked = o.kicked && !o.tackling;
  switch (o.count) {
    case 1: case 2: break;
    case 3: p.point_dir = o.number[2]; break;
    case 4: p.dist_chg = o.number[2]; p.dir_chg = o.number[3]; break;
    case 6: case 7:
      p.dist_chg = o.number[2];
      p.dir_chg = o.number[3];
      p.body_dir = o.number[4];
      p.head_dir = o.number[5];
      if (o.count == 7) p.point_dir = o.number[6];
      break;
    default: return false;
  }
  out.players.push_back(std::move(p));
  return true;
}

// "f r t 10" from the name parts, as the generic reader joins them (atoms only, at most 31 characters).
bool joinedName(const Object& o, std::array<char, 32>& buffer, std::string_view& out) {
  std::size_t used = 0;
  for (int k = 0; k < o.name_count; ++k) {
    const Word& part = o.name[static_cast<std::size_t>(k)];
    if (part.is_string || used + part.text.size() + 1 > buffer.size()) return false;
    if (used > 0) buffer[used++] = ' ';
    for (char c : part.text) buffer[used++] = c;
  }
  out = std::string_view(buffer.data(), used);
  return true;
}

bool addObject(const Object& o, VisualObservation& out, int& landmark_hint) {
  const std::string_view kind = o.name[0].text;
  if (kind == "p" || kind == "P") return addPlayer(o, kind == "P", out);
  if (kind == "b" || kind == "B") {
    SeenBall b;
    b.close_form = kind == "B";
    distDir(o, b.dist, b.dir);
    if (o.count >= 4) {
      b.dist_chg = o.number[2];
      b.dir_chg = o.number[3];
    }
    out.ball = b;
    return true;
  }
  if (kind == "F" || kind == "G") {
    CloseLandmark c;
    c.goal = kind == "G";
    distDir(o, c.dist, c.dir);
    out.close_landmarks.push_back(c);
    return true;
  }
  std::array<char, 32> buffer{};
  std::string_view joined;
  if (!joinedName(o, buffer, joined)) return false;
  if (kind == "l") {
    const auto index = fieldLineIndex(joined);
    if (!index) return false;
    SeenLine l;
    l.index = *index;
    distDir(o, l.dist, l.dir);
    out.lines.push_back(l);
    return true;
  }
  if (kind == "f" || kind == "g") {
    const auto index = landmarkIndexFrom(joined, landmark_hint);
    if (!index) return false;
    SeenLandmark f;
    f.index = *index;
    distDir(o, f.dist, f.dir);
    if (o.count >= 4) {
      f.dist_chg = o.number[2];
      f.dir_chg = o.number[3];
    }
    out.landmarks.push_back(f);
    return true;
  }
  return false;
}

}  // namespace

std::optional<int> landmarkIndexFrom(std::string_view name, int& hint) {
  const auto& table = landmarks();
  for (int k = 0; k < kLandmarkCount; ++k) {
    const int i = (hint + k) % kLandmarkCount;
    if (table[static_cast<std::size_t>(i)].name == name) {
      hint = (i + 1) % kLandmarkCount;
      return i;
    }
  }
  return std::nullopt;
}

bool scanSee(std::string_view text, VisualObservation& out) {
  Scanner in(text);
  std::string_view head, time;
  bool is_string = false;
  if (!in.take('(') || !in.word(head, is_string) || is_string || head != "see") return false;
  if (!in.word(time, is_string) || is_string) return false;
  const auto t = sexp::parseInt(time);
  if (!t) return false;
  out.time = static_cast<int>(*t);
  out.landmarks.clear();
  out.close_landmarks.clear();
  out.lines.clear();
  out.ball.reset();
  out.players.clear();
  int landmark_hint = 0;
  Object o;
  while (!in.take(')')) {
    if (!readObject(in, o) || !addObject(o, out, landmark_hint)) return false;
  }
  in.skipSpace();
  return in.atEnd();
}

}  // namespace pg
