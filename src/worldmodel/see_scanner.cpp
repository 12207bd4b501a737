// A one-pass reader for the plain see messages the server sends, straight from the text: building the
// generic S-expression tree first cost a player more than everything else it does with a see.
// It accepts only what the generic reader (parseSee on a sexp::Document) reads without complaint,
// gives exactly the same VisualObservation, and declines everything else (unusual forms and all
// errors), which then goes the generic way, with its error messages.
// It reads each character about once: numbers are computed on the way to their end (with
// readWireNumber's formula; unusual ones are handed to readWireNumber whole), and a landmark's name
// is looked up as one packed word, in a hash table.
#include "worldmodel/see_scanner.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

#include "common/field/landmarks.h"
#include "common/sexp/sexp_reader.h"
#include "worldmodel/wire_number.h"

namespace pg {
namespace {

bool isDigit(char c) { return static_cast<unsigned>(c - '0') <= 9u; }

// A name of at most 8 characters (every landmark's), its bytes packed into one word, zero padded,
// so that comparing two is comparing two words. Distinct names give distinct packed names.
struct PackedName {
  std::uint64_t bytes = 0;
  std::size_t size = 0;
  bool operator==(const PackedName&) const = default;

  static constexpr std::size_t kMaxSize = 8;
  // False when `text` is too long to be a landmark's name.
  bool pack(std::string_view text) {
    if (text.size() > kMaxSize) return false;
    bytes = 0;
    size = text.size();
    for (std::size_t i = size; i-- > 0;) bytes = bytes << 8 | static_cast<unsigned char>(text[i]);  // text[0] lowest
    return true;
  }
  // pack() for a text that is followed by enough readable bytes to make 8: one load, not a loop.
  bool packPadded(std::string_view text) {
    if constexpr (std::endian::native != std::endian::little) return pack(text);
    if (text.size() > kMaxSize) return false;
    std::uint64_t word = 0;
    std::memcpy(&word, text.data(), sizeof word);
    size = text.size();
    bytes = size == kMaxSize ? word : word & ((std::uint64_t{1} << (8 * size)) - 1);
    return true;
  }
};

// The landmarks by their packed names in an open-addressing hash table. Under its multiplier
// (found by a search) the 55 names take 55 different slots, so a landmark is found at the first
// probe; the probing on is only there to be right whatever the names.
class LandmarkTable {
 public:
  LandmarkTable() {
    slots_.fill(-1);
    for (std::size_t i = 0; i < names_.size(); ++i) {
      names_[i].pack(landmarks()[i].name);
      std::size_t s = slot(names_[i]);
      while (slots_[s] >= 0) s = (s + 1) % kSlots;
      slots_[s] = static_cast<std::int8_t>(i);
    }
  }
  static const LandmarkTable& instance() {
    static const LandmarkTable table;
    return table;
  }
  // The index into landmarks(); as names are unique, the only one landmarkIndex() can give.
  std::optional<int> find(const PackedName& name) const {
    for (std::size_t s = slot(name);; s = (s + 1) % kSlots) {  // ends: most slots are empty
      const int i = slots_[s];
      if (i < 0) return std::nullopt;
      if (names_[static_cast<std::size_t>(i)] == name) return i;
    }
  }

 private:
  static constexpr std::size_t kSlots = 128;
  static std::size_t slot(const PackedName& name) { return (name.bytes * 0xF857FEB3E20BD89Fu) >> 57; }
  std::array<PackedName, kLandmarkCount> names_{};
  std::array<std::int8_t, kSlots> slots_{};
};

struct Word {
  std::string_view text;
  bool is_string = false;
};

// What a token after an object's name is; anything else makes the see one to decline.
enum class Value { Number, Tackling, Kicked, Bad };

// A cursor over a text that ends with ')' (scanSee declines others), which the cursor never passes:
// that last ')' stops every loop over spaces, atom characters or digits, so none of them needs an
// end check, and only close() must tell it from the ')' of an object.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : p_(text.data()), last_(text.data() + text.size() - 1) {}

  // The next character after any space, not consumed.
  char next() {
    if (*p_ == ' ') ++p_;  // the one space the server writes between tokens, without a loop
    while (isWireSpace(*p_)) ++p_;
    return *p_;
  }
  // Past the '(' that next() returned; false for anything else.
  bool open() {
    if (next() != '(') return false;
    ++p_;
    return true;
  }
  // Past the ')' that next() returned, which closes a list inside the see; false for the see's own.
  bool close() {
    if (p_ == last_) return false;
    ++p_;
    return true;
  }
  // At the last ')', which next() returned: the see's own when everything before it was read.
  bool atLast() const { return p_ == last_; }
  const char* position() const { return p_; }

  // The token where next() stopped when it is an atom (at least one character) or a string; false
  // for anything else.
  bool word(Word& out) {
    if (*p_ == '"') {
      const char* close = std::find(p_ + 1, last_, '"');
      if (close == last_) return false;
      out = {std::string_view(p_ + 1, close), true};
      p_ = close + 1;
      return true;
    }
    if (endsWireAtom(*p_)) return false;  // '(', ')' or a NUL
    const char* start = p_;
    p_ = atomEnd(p_ + 1);
    out = {std::string_view(start, p_), false};
    return true;
  }

  // Where next() stopped, at a name's first part: true when it is f or g, a landmark's kind.
  bool atLandmark() const { return (*p_ == 'f' || *p_ == 'g') && endsWireAtom(p_[1]); }
  // A landmark's whole name, packed as written: from its kind to the ')' that closes it, which is
  // left for close(). The generic reader joins the parts with single spaces ("f r t 10"), and the
  // server writes them so, giving the same text; any other writing of the name holds what no
  // landmark's name does (two spaces, another space, a quote, a list), so it is declined, never
  // misread. False also for names too long for a landmark's.
  bool landmarkName(PackedName& out) {
    const char* start = p_;
    while (!endsWireAtoms(*p_)) ++p_;
    if (*p_ != ')') return false;
    const std::string_view name(start, p_);
    return last_ - start >= 7 ? out.packPadded(name) : out.pack(name);
  }

  // The token where next() stopped (not at a ')'). A plain decimal is computed on the way to its
  // end exactly as readWireNumber computes it; anything else is read as a whole atom.
  Value value(double& number) {
    if (const char* end = readPlainDecimal(p_, number)) {
      p_ = end;
      return Value::Number;
    }
    return unusualValue(number);  // exponents, long mantissas, flags, strings, lists
  }

 private:
  static const char* atomEnd(const char* q) {
    while (!endsWireAtom(*q)) ++q;
    return q;
  }
  Value unusualValue(double& number) {
    const char* start = p_;
    p_ = atomEnd(p_);
    const std::string_view atom(start, p_);
    if (atom.empty()) return Value::Bad;  // a string, a list or a NUL
    if (const auto d = readWireNumber(atom)) {
      number = *d;
      return Value::Number;
    }
    if (atom == "t") return Value::Tackling;
    if (atom == "k") return Value::Kicked;
    return Value::Bad;
  }

  const char* p_;
  const char* last_;  // the text's last character, a ')'
};

// Name parts and values of one object, as the generic reader would see them.
struct Object {
  std::array<Word, 8> name{};  // of an f or g only the kind: its name is read whole, as `landmark`
  int name_count = 0;
  PackedName landmark;
  std::array<double, 8> number{};
  int count = 0;
  bool tackling = false;
  bool kicked = false;
};

// Fills `o` afresh; the parts it does not read keep old values, which nothing reads past the counts
// (clearing a whole Object for each of a see's 40-odd objects cost a twentieth of the scan).
bool readObject(Scanner& in, Object& o) {
  o.tackling = false;
  o.kicked = false;
  if (!in.open() || !in.open()) return false;
  std::size_t parts = 0;  // counted in a register, stored once
  in.next();
  if (in.atLandmark()) {
    o.name[parts++] = {std::string_view(in.position(), 1), false};
    if (!in.landmarkName(o.landmark)) return false;
  } else {
    for (char c = in.next(); c != ')'; c = in.next()) {
      if (parts == o.name.size() || !in.word(o.name[parts++])) return false;
    }
  }
  o.name_count = static_cast<int>(parts);
  if (!in.close() || parts == 0 || o.name[0].is_string) return false;
  std::size_t values = 0;
  for (char c = in.next(); c != ')'; c = in.next()) {
    double d = 0.0;
    switch (in.value(d)) {
      case Value::Number:
        if (values == o.number.size()) return false;
        o.number[values++] = d;
        break;
      case Value::Tackling: o.tackling = true; break;
      case Value::Kicked: o.kicked = true; break;
      case Value::Bad: return false;
    }
  }
  o.count = static_cast<int>(values);
  return in.close() && values >= 1;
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

// The uniform number part: the usual "1" to "9" directly, anything else as the generic reader does.
std::optional<long long> uniformNumber(std::string_view text) {
  if (text.size() == 1 && isDigit(text[0])) return text[0] - '0';
  return sexp::parseInt(text);
}

bool addPlayer(const Object& o, bool close, VisualObservation& out) {
  // Check the name and the count before taking a list entry, so a declined object adds nothing.
  int unum = 0;
  bool goalie = false;
  if (o.name_count >= 3) {
    if (o.name[2].is_string) return false;
    const auto u = uniformNumber(o.name[2].text);
    if (!u || *u < 1 || *u > 11) return false;
    unum = static_cast<int>(*u);
    if (o.name_count >= 4) {
      if (o.name[3].text != "goalie") return false;
      goalie = true;
    }
  }
  switch (o.count) {
    case 1: case 2: case 3: case 4: case 6: case 7: break;
    default: return false;
  }
  // Filled in place: the lists are recycled, and a team name is short enough not to allocate.
  SeenPlayer& p = out.players.emplace_back();
  p.close_form = close;
  if (o.name_count >= 2) p.team.assign(o.name[1].text);
  p.unum = unum;
  p.goalie = goalie;
  distDir(o, p.dist, p.dir);
  p.tackling = o.tackling;
  p.kicked = o.kicked && !o.tackling;
  switch (o.count) {
    case 3: p.point_dir = o.number[2]; break;
    case 4: p.dist_chg = o.number[2]; p.dir_chg = o.number[3]; break;
    case 6: case 7:
      p.dist_chg = o.number[2];
      p.dir_chg = o.number[3];
      p.body_dir = o.number[4];
      p.head_dir = o.number[5];
      if (o.count == 7) p.point_dir = o.number[6];
      break;
    default: break;
  }
  return true;
}

// "l b" from the name parts, as the generic reader joins them (atoms only, at most 31 characters).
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

bool addObject(const Object& o, VisualObservation& out) {
  const std::string_view kind = o.name[0].text;
  if (kind.size() != 1) return false;  // every kind is one letter
  switch (kind[0]) {
    case 'p': case 'P': return addPlayer(o, kind[0] == 'P', out);
    case 'b': case 'B': {
      SeenBall b;
      b.close_form = kind[0] == 'B';
      distDir(o, b.dist, b.dir);
      if (o.count >= 4) {
        b.dist_chg = o.number[2];
        b.dir_chg = o.number[3];
      }
      out.ball = b;
      return true;
    }
    case 'F': case 'G': {
      CloseLandmark c;
      c.goal = kind[0] == 'G';
      distDir(o, c.dist, c.dir);
      out.close_landmarks.push_back(c);
      return true;
    }
    case 'l': {
      std::array<char, 32> buffer{};
      std::string_view joined;
      if (!joinedName(o, buffer, joined)) return false;
      const auto index = fieldLineIndex(joined);
      if (!index) return false;
      SeenLine l;
      l.index = *index;
      distDir(o, l.dist, l.dir);
      out.lines.push_back(l);
      return true;
    }
    case 'f': case 'g': {
      const auto index = LandmarkTable::instance().find(o.landmark);
      if (!index) return false;
      double dist = 0.0, dir = 0.0;
      distDir(o, dist, dir);
      // Every member given: emplace_back() alone would value-initialise, zeroing the entry first.
      if (o.count >= 4)
        out.landmarks.emplace_back(*index, dist, dir, o.number[2], o.number[3]);
      else
        out.landmarks.emplace_back(*index, dist, dir, std::nullopt, std::nullopt);
      return true;
    }
    default: return false;
  }
}

}  // namespace

std::optional<int> landmarkIndexFrom(std::string_view name, int& hint) {
  PackedName packed;
  if (!packed.pack(name)) return std::nullopt;  // longer than every landmark's name
  const auto index = LandmarkTable::instance().find(packed);
  if (index) hint = (*index + 1) % kLandmarkCount;
  return index;
}

bool scanSee(std::string_view text, VisualObservation& out) {
  if (!text.ends_with(')')) return false;  // what Scanner relies on
  Scanner in(text);
  Word head, time;
  if (!in.open()) return false;
  in.next();
  if (!in.word(head) || head.is_string || head.text != "see") return false;
  in.next();
  if (!in.word(time) || time.is_string) return false;
  const auto t = sexp::parseInt(time.text);
  if (!t) return false;
  out.time = static_cast<int>(*t);
  out.landmarks.clear();
  out.close_landmarks.clear();
  out.lines.clear();
  out.ball.reset();
  out.players.clear();
  Object o;
  while (in.next() != ')') {
    if (!readObject(in, o) || !addObject(o, out)) return false;
  }
  return in.atLast();
}

}  // namespace pg
