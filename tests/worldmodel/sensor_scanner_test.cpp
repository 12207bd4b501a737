// The one-pass readers of see and sense_body (and their number reader) against the generic
// S-expression reader: on the rcssserver captures, on hand-made edge cases, on damaged copies.
#include "common/field/landmarks.h"
#include "worldmodel/body_scanner.h"
#include "worldmodel/see_scanner.h"
#include "worldmodel/sensor_parser.h"
#include "worldmodel/wire_number.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "fixture_lines.h"
#include "sensor_text.h"

namespace pg {
namespace {

using test::describe;
using test::recvText;

// The one-pass see reader must agree with the generic one on every see it accepts, accept every
// see the server sent in the fixtures, and decline whatever the generic reader finds malformed.
// Damaged copies (characters dropped, replaced, cut off) probe the edges.
TEST(SeeScanner, AgreesWithTheGenericReader) {
  std::vector<std::string> sees;
  for (const std::string file : {"session-v19.log", "see-samples.log"})
    for (const auto& line : test::readLines(file))
      if (const auto at = line.find("(see "); at != std::string::npos) sees.push_back(line.substr(at));
  ASSERT_GT(sees.size(), 100u);
  sexp::Document document;
  const auto generic = [&](const std::string& text) -> SensorMessage {
    if (auto error = document.parse(text)) return MalformedMessage{"unreadable"};
    return parseSee(document.top());
  };
  VisualObservation scanned;
  for (const auto& text : sees) {
    ASSERT_TRUE(scanSee(text, scanned)) << text;
    const SensorMessage reference = generic(text);
    ASSERT_TRUE(std::holds_alternative<VisualObservation>(reference)) << text;
    EXPECT_EQ(describe(scanned), describe(std::get<VisualObservation>(reference))) << text;
  }
  std::mt19937 rng(7);
  // With tabs, NULs and exponent letters: the one-pass reader has its own paths for them.
  const char noise[] = "() \"-.0123456789e+abcfglrpbtkBFGP\tE\0";
  int accepted = 0, declined = 0;
  for (int round = 0; round < 20; ++round) {
    for (const auto& original : sees) {
      std::string text = original;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const std::size_t at = rng() % text.size();
        const char c = noise[rng() % (sizeof noise - 1)];
        switch (rng() % 4) {
          case 0: text.erase(at, 1); break;
          case 1: text[at] = c; break;
          case 2: text.insert(at, 1, c); break;
          default: text.resize(at); break;
        }
      }
      const SensorMessage reference = generic(text);
      if (scanSee(text, scanned)) {
        ++accepted;
        ASSERT_TRUE(std::holds_alternative<VisualObservation>(reference)) << text;
        ASSERT_EQ(describe(scanned), describe(std::get<VisualObservation>(reference))) << text;
      } else {
        ++declined;
      }
    }
  }
  EXPECT_GT(accepted, 100);  // both sides of the comparison were exercised
  EXPECT_GT(declined, 100);
}

// Hand-made sees at the edges of the one-pass reader's fast paths: each it accepts must read as the
// generic reader reads it, the plain ones must be accepted, the malformed ones declined.
TEST(SeeScanner, AgreesOnHandMadeEdges) {
  sexp::Document document;
  const auto generic = [&](const std::string& text) -> SensorMessage {
    if (auto error = document.parse(text)) return MalformedMessage{"unreadable"};
    return parseSee(document.top());
  };
  VisualObservation scanned;
  const auto agrees = [&](const std::string& text) {
    const SensorMessage reference = generic(text);
    if (!scanSee(text, scanned)) return false;
    EXPECT_TRUE(std::holds_alternative<VisualObservation>(reference)) << text;
    if (const auto* see = std::get_if<VisualObservation>(&reference)) {
      EXPECT_EQ(describe(scanned), describe(*see)) << text;
    }
    return true;
  };
  // Plain forms the server sends: accepted, with the generic reader's values.
  for (const char* text : {
           "(see 0)",
           "(see 12 ((f c) 8.7 1 -0 -0.3) ((f r t 10) 66 -8) ((g r) 60.3 0) ((f g r b) 60.9 7 0.5 -1))",
           "(see 7 ((f t r 50) 40.4 -20) ((f b l 40) 1.5) ((f l 0) 65.4 0) ((f p l c) 43.8 0 0 0))",
           "(see 3 ((p \"Left\" 11 goalie) 6 0 0 0 0 0) ((p \"Right\" 10) 24.5 -11 0 0 150 150 45))",
           "(see 3 ((p \"Left\" 1) 18.2 0 t) ((p \"Left\" 2) 18.2 0 k) ((p \"Left\" 3) 18.2 0 k t) ((p \"x\") 3 4))",
           "(see 3 ((p) 60.3 0) ((P) 1.2 170) ((B) 0.8 -120) ((F) 2 150) ((G) 3.5 -160) ((b) 8.2 0 0 0))",
           "(see 3 ((p Left 4) 24.5 -53 0 0) ((p \"Left Side (2)\" 5) 30 -30 12.5))",
           "(see 3 ((l b) 37.7 -64) ((l r) 60.3 -90))",
           "(see 3 ((f c) 1e2 -2.5e-3) ((f c t) 1E+2 3.) ((f c b) .5 -.25))",
           "(see 3 ((f c) 123456789012345 0.000000000000001) ((f c t) 1234567890123456 12.34567890123456789))",
           "(see 3 ((f c) 9007199254740993 -0.0))",
           "(see 3\t((f c)\t8.7  1)  ((f r t)   1 \n2) )",
       })
    EXPECT_TRUE(agrees(text)) << text;
  // Valid but unusual forms: either way, never read differently (agrees() checks when accepted).
  for (const char* text : {
           "(see 3 ((f  c) 1 2))", "(see 3 ((f\tc) 1 2))", "(see 3 (( f c ) 1 2))", "(see 3 ((f c ) 1 2))",
           "(see 3 ((p \"a\" 07) 1 2))", "(see 3 ((p \"a\" \"goalie\") 1 2))", "(see 3 ((p a 3 \"goalie\") 1 2))",
           "(see 3 ((F x y) 1 2))", "(see 3 ((b \"x\") 1 2))", "(see 3 ((p \"a\" 3 goalie x) 1 2))",
           "(see 3 ((l b) 1 2)) ", "(see 3 ((f c) 1 2))(see 4)", "(see 3 ((f c) 1 2 3 4 5 6 7 8))",
       })
    agrees(text);
  // Malformed: the generic reader refuses them, so the one-pass reader must decline.
  for (const char* text : {
           "(see 3 ((f x) 1 2))", "(see 3 ((f c \"t\") 1 2))", "(see 3 ((f \"c\") 1 2))", "(see 3 ((g) 1 2))",
           "(see 3 ((f c)) 1 2)", "(see 3 ((f c) 1 2)", "(see 3 ((f c) 1 2)))", "(see 3 ((f (c)) 1 2))",
           "(see 3 ((f c) 1 2 3 4 5 6 7 8 9))", "(see 3 ((f c) 1e 2))", "(see 3 ((f c) 1.2.3 2))",
           "(see 3 ((f c) - 2))", "(see 3 ((f c) . 2))", "(see 3 ((f c) x 2))", "(see 3 ((f c) \"1\" 2))",
           "(see 3 ((f c) inf 2))", "(see 3 ((f c) 1 (2)))", "(see 3 ((f c)))", "(see 3 ((p \"a\" 12) 1 2))",
           "(see 3 ((p \"a\" 0) 1 2))", "(see 3 ((p \"a\" \"3\") 1 2))", "(see 3 ((p \"a\" 3 goal) 1 2))",
           "(see 3 ((p \"a\" 3) 1 2 3 4 5))", "(see 3 ((p \"a\" 3) 1 2 3 4 5 6 7 8))", "(see 3 ((x) 1 2))",
           "(see 3 ((ff c) 1 2))", "(see 3 ((l x) 1 2))", "(see 3 ((l \"b\") 1 2))", "(see 3 (() 1 2))",
           "(see 3 ((\"f\" c) 1 2))", "(see x ((f c) 1 2))", "(see \"3\")", "(see)",
           "(see 3 (f c) 1 2)", "(see 3 ((f c) 1 2) x)", "(see 3 ((f c\"2) 1 2))",
       }) {
    ASSERT_FALSE(std::holds_alternative<VisualObservation>(generic(text))) << text;
    EXPECT_FALSE(scanSee(text, scanned)) << text;
  }
  EXPECT_FALSE(scanSee("(seen 3)", scanned));  // parseSee leaves the head to its caller
  using namespace std::string_literals;  // NULs inside the text
  for (const std::string& text : {"(see 3 ((f c) 1\0 2))"s, "(see 3 ((f c\0) 1 2))"s, "(see 3 ((p \"a\" 3\0) 1 2))"s,
                                 "(see 3 ((f c) 1 2)\0)"s, "(see 3\0)"s}) {
    ASSERT_FALSE(std::holds_alternative<VisualObservation>(generic(text))) << text;
    EXPECT_FALSE(scanSee(text, scanned)) << text;
  }
}

TEST(SeeScanner, LandmarkLookupIsTheTableSearch) {
  for (int i = 0; i < kLandmarkCount; ++i) {
    const std::string_view name = landmarks()[static_cast<std::size_t>(i)].name;
    for (const int start : {0, i, (i + 1) % kLandmarkCount, kLandmarkCount - 1}) {
      int hint = start;
      EXPECT_EQ(landmarkIndexFrom(name, hint), i) << name;
      EXPECT_EQ(hint, (i + 1) % kLandmarkCount) << name;
    }
  }
  using namespace std::string_view_literals;
  for (const std::string_view name : {""sv, "f"sv, "f x"sv, "f c "sv, "f  c"sv, "f r t 100"sv, "f c\0"sv, "l b"sv}) {
    int hint = 17;
    EXPECT_EQ(landmarkIndexFrom(name, hint), std::nullopt) << name;
    EXPECT_EQ(hint, 17);
  }
}

std::string describe(const BodySense& b) {
  std::ostringstream o;
  o.precision(17);
  o << b.time << ' ' << b.high_quality << ' ' << static_cast<int>(b.view_width) << ' ' << b.stamina << ' ' << b.effort
    << ' ' << b.capacity << ' ' << b.speed << ' ' << b.speed_dir << ' ' << b.head_angle << ' ' << b.kick_count << ' '
    << b.dash_count << ' ' << b.turn_count << ' ' << b.say_count << ' ' << b.turn_neck_count << ' ' << b.catch_count
    << ' ' << b.move_count << ' ' << b.change_view_count << ' ' << b.change_focus_count << ' ' << b.arm_movable << ' '
    << b.arm_expires << ' ' << b.pointto_count << ' ' << b.arm_target_dist << ' ' << b.arm_target_dir << ' '
    << (b.attention_side ? static_cast<int>(*b.attention_side) : -1) << ' ' << b.attention_unum << ' '
    << b.attention_count << ' ' << b.tackle_expires << ' ' << b.tackle_count << ' ' << b.collided_ball
    << b.collided_player << b.collided_post << ' ' << b.foul_charged << ' ' << static_cast<int>(b.card) << ' '
    << b.focus_dist << ' ' << b.focus_dir;
  return o.str();
}

// The one-pass sense_body reader against the generic one, as for the see (BodyScanner declines
// entries it does not know, where the generic reader ignores them). Each text goes through the whole
// scanner and through its two ways separately: whatever the protocol-19 layout path accepts, the
// generic reader and the entry-by-entry path must accept with the same result.
class BodyScannerCheck {
 public:
  // Compares all readers on `text`; true when the layout path took it.
  bool check(const std::string& text) {
    const SensorMessage reference = generic(text);
    const bool readable = std::holds_alternative<BodySense>(reference);
    const std::string expected = readable ? describe(std::get<BodySense>(reference)) : "";
    BodySense scanned;
    if (scanSenseBody(text, scanned)) {
      EXPECT_TRUE(readable) << text;
      if (readable) {
        EXPECT_EQ(describe(scanned), expected) << text;
      }
    }
    BodySense entries;
    const bool by_entries = scanSenseBodyEntries(text, entries);
    if (by_entries) {
      EXPECT_TRUE(readable) << text;
      if (readable) {
        EXPECT_EQ(describe(entries), expected) << text;
      }
    }
    BodySense layout;
    if (!scanSenseBodyLayout(text, layout)) return false;
    EXPECT_TRUE(readable) << text;
    EXPECT_TRUE(by_entries) << text;  // a message in the layout has only known entries
    if (readable) {
      EXPECT_EQ(describe(layout), expected) << text;
    }
    return true;
  }
  // The generic reader's result, for the tests that need to know whether it accepts.
  SensorMessage generic(const std::string& text) {
    if (auto error = document_.parse(text)) return MalformedMessage{"unreadable"};
    return parseSenseBody(document_.top());
  }

 private:
  sexp::Document document_;
};

const std::string kTypicalBody =
    "(sense_body 349 (view_mode high normal) (stamina 7462.83 0.993166 114877) (speed 0.03 -69) (head_angle 1) "
    "(kick 0) (dash 261) (turn 65) (say 0) (turn_neck 260) (catch 0) (move 2) (change_view 12) (change_focus 0) "
    "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) "
    "(count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(BodyScanner, AgreesWithTheGenericReader) {
  std::vector<std::string> bodies;
  for (const std::string file : {"session-v19.log", "physics-noise-off-raw.log"})
    for (const auto& line : test::readLines(file))
      if (const auto at = line.find("(sense_body "); at != std::string::npos && line.starts_with("recv")) {
        std::string text = line.substr(at);
        while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
        bodies.push_back(text);
      }
  ASSERT_GT(bodies.size(), 200u);
  BodyScannerCheck readers;
  std::size_t readable = 0, by_layout = 0;
  BodySense scanned;
  for (const auto& text : bodies) {
    if (!std::holds_alternative<BodySense>(readers.generic(text))) continue;
    ++readable;
    ASSERT_TRUE(scanSenseBody(text, scanned)) << text;
    if (readers.check(text)) ++by_layout;
  }
  // The real server prints its sense_body in the layout, collisions and focus targets included.
  EXPECT_EQ(by_layout, readable);
  std::mt19937 rng(9);
  const char noise[] = "() \"-.0123456789e+abcfglrnoptkv_";
  int accepted = 0, declined = 0, damaged_by_layout = 0;
  for (int round = 0; round < 20; ++round) {
    for (const auto& original : bodies) {
      std::string text = original;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const std::size_t at = rng() % text.size();
        switch (rng() % 3) {
          case 0: text.erase(at, 1); break;
          case 1: text[at] = noise[rng() % (sizeof noise - 1)]; break;
          default: text.resize(at); break;
        }
      }
      if (readers.check(text)) ++damaged_by_layout;
      if (scanSenseBody(text, scanned)) ++accepted;
      else ++declined;
    }
  }
  EXPECT_GT(accepted, 100);
  EXPECT_GT(declined, 100);
  EXPECT_GT(damaged_by_layout, 100);  // edits of values that keep the layout
}

// Small departures from the layout, one at a time: each either stays in the layout (and must read
// as the generic reader does) or leaves it (and must still agree, read entry by entry or declined).
TEST(BodyScanner, LayoutVariantsAgreeWithTheGenericReader) {
  BodyScannerCheck readers;
  ASSERT_TRUE(readers.check(kTypicalBody));
  struct Variant {
    std::string from, to;
    bool in_layout;  // whether the layout path should still take it
  };
  const std::vector<Variant> variants{
      // Other values in the layout.
      {"(sense_body 349", "(sense_body 0", true},
      {"(sense_body 349", "(sense_body 999999999", true},
      {"high normal", "low narrow", true},
      {"high normal", "high wide", true},
      {"(stamina 7462.83 0.993166 114877)", "(stamina 8000 1 130600)", true},
      {"(speed 0.03 -69)", "(speed 0.03 -0)", true},   // a negative zero stays negative
      {"(speed 0.03 -69)", "(speed -0.0 -.5)", true},
      {"(speed 0.03 -69)", "(speed 5. 180)", true},
      {"(stamina 7462.83", "(stamina 7.46283e+03", true},  // an exponent: readWireNumber's way
      {"(stamina 7462.83", "(stamina 7462.830000000000001", true},  // 19 digits: readWireNumber's way
      {"(head_angle 1)", "(head_angle -90)", true},
      {"(dash 261)", "(dash -0)", true},
      {"(target none)", "(target l 3)", true},
      {"(target none)", "(target r 11)", true},
      {"(collision none)", "(collision (ball))", true},
      {"(collision none)", "(collision (ball) (player) (post))", true},
      {"(collision none)", "(collision (player) (post))", true},
      {"(collision none)", "(collision)", true},
      {"(card none)", "(card yellow)", true},
      {"(card none)", "(card red)", true},
      {"(target 0 0)", "(target 12.3 -45)", true},
      {"(focus_point 0 0)", "(focus_point 3.7 -12.5)", true},
      // Departures the layout path leaves to the entry-by-entry reader (or to the generic one).
      {"(kick 0) ", "(kick  0) ", false},
      {"(kick 0) ", "(kick 0)  ", false},
      {"(sense_body 349 ", "( sense_body 349 ", false},
      {"(focus_point 0 0))", "(focus_point 0 0) )", false},
      {"(focus_point 0 0))", "(focus_point 0 0))\n ", false},
      {"(focus_point 0 0))", "(focus_point 0 0)) x", false},
      {" (change_focus 0)", "", false},  // a v17 message
      {" (focus_point 0 0)", "", false},
      {" (arm (movable 0) (expires 0) (target 0 0) (count 0))", "", false},
      {"(stamina 7462.83 0.993166 114877)", "(stamina 7462.83 0.993166)", false},
      {"(dash 261) (turn 65)", "(turn 65) (dash 261)", false},
      {"(collision none)", "(collision (post) (ball))", false},
      {"(collision none)", "(collision ball)", false},
      {"(collision none)", "(collision (ball) none)", false},
      {"(collision none)", "(collision bell)", false},
      {"(card none)", "(card blue)", false},
      {"(target none)", "(target x 3)", false},
      {"(target none)", "(target l)", false},
      {"(target none)", "(target l 3 4)", false},
      {"(target none)", "(target none 4)", false},
      {"(dash 261)", "(dash +261)", false},
      {"(dash 261)", "(dash 2.5)", false},
      {"(dash 261)", "(dash 1234567890)", false},
      {"(dash 261)", "(dash 4294967297)", false},  // from_chars and the cast to int: 1
      {"(dash 261)", "(dash 99999999999999999999)", false},
      {"(dash 261)", "(dash 26a)", false},
      {"(speed 0.03 -69)", "(speed 0.03.1 -69)", false},
      {"(speed 0.03 -69)", "(speed - -69)", false},
      {"(speed 0.03 -69)", "(speed 0x3 -69)", false},
      {"(speed 0.03 -69)", "(speed inf -69)", false},
      {"(speed 0.03 -69)", "(speed 0.03 \"-69\")", false},
      {"(view_mode high normal)", "(view_mode high normals)", false},
      {"(view_mode high normal)", "(view_mode medium normal)", false},
      {"(sense_body 349", "(sense_body 3.5", false},
      {"(head_angle 1)", "(head_angle 1) (newer 7)", false},
      {"(tackle (expires 0) (count 0))", "(tackle (count 0) (expires 0))", false},
  };
  int by_layout = 0, readable_outside = 0;
  for (const auto& v : variants) {
    const std::string text = replaced(kTypicalBody, v.from, v.to);
    const bool took = readers.check(text);
    EXPECT_EQ(took, v.in_layout) << text;
    by_layout += took;
    BodySense scanned;
    if (!took && scanSenseBody(text, scanned)) ++readable_outside;
  }
  EXPECT_GT(by_layout, 15);
  EXPECT_GT(readable_outside, 10);  // the entry-by-entry reader was exercised too
  // Whether the spot checks hold what they say (the values are read, not left at defaults).
  BodySense b;
  ASSERT_TRUE(scanSenseBodyLayout(replaced(kTypicalBody, "(speed 0.03 -69)", "(speed 0.03 -0)"), b));
  EXPECT_TRUE(std::signbit(b.speed_dir));
  ASSERT_TRUE(scanSenseBodyLayout(replaced(kTypicalBody, "(target none)", "(target l 3)"), b));
  EXPECT_EQ(b.attention_side, Side::Left);
  EXPECT_EQ(b.attention_unum, 3);
  ASSERT_TRUE(scanSenseBody(replaced(kTypicalBody, "(dash 261)", "(dash 4294967297)"), b));
  EXPECT_EQ(b.dash_count, 1);
  ASSERT_TRUE(scanSenseBodyLayout(kTypicalBody, b));
  EXPECT_EQ(describe(b), "349 1 1 7462.8299999999999 0.99316599999999999 114877 0.029999999999999999 -69 1 0 "
                         "261 65 0 260 0 2 12 0 0 0 0 0 0 -1 0 0 0 0 000 0 0 0 0");
}

TEST(WireNumber, IsExactlyTheGenericNumberReader) {
  std::mt19937_64 rng(11);
  const auto same = [](const std::string& text) {
    const auto fast = readWireNumber(text);
    const auto reference = sexp::parseDouble(text);
    ASSERT_EQ(fast.has_value(), reference.has_value()) << text;
    if (fast) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(*fast), std::bit_cast<std::uint64_t>(*reference)) << text;
    }
  };
  for (const char* text : {"0", "-0", "-0.0", "5.", ".5", "-.5", "1e5", "1e-05", "2.5e+3", "", "-", ".", "1..2",
                           "1-2", "abc", "inf", "nan", "0x10", "123456789012345", "1234567890123456", "0.1",
                           "99.99", "-180", "0.000000000000001", "9007199254740993", "12.34567890123456789"})
    same(text);
  for (int i = 0; i < 200000; ++i) {
    // Decimals as the server prints them, with 1 to 17 digits and 0 to 16 of them after the point.
    const int digits = 1 + static_cast<int>(rng() % 17);
    const int fraction = static_cast<int>(rng() % static_cast<std::uint64_t>(digits));
    std::string text = rng() % 2 ? "-" : "";
    for (int d = 0; d < digits; ++d) {
      if (d == digits - fraction && fraction > 0) text += '.';
      text += static_cast<char>('0' + rng() % 10);
    }
    same(text);
  }
}


}  // namespace
}  // namespace pg
