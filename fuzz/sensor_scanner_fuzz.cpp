// Differential fuzz target: the one-pass see and sense_body scanners (worldmodel/see_scanner,
// body_scanner) against the generic reader (sexp::Document + parseSee / parseSenseBody) on the same
// bytes. A scanner may decline anything; when it accepts, the generic reader must read the text as
// the same kind of message with every field bit for bit equal. Any difference, crash or sanitizer
// report is a bug. Seeded by scripts/fuzz.sh with the sees and sense_bodies of tests/data.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

#include "common/sexp/sexp_reader.h"
#include "worldmodel/body_scanner.h"
#include "worldmodel/see_scanner.h"
#include "worldmodel/sensor_parser.h"

namespace {

using namespace pg;

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

bool same(const SeenLandmark& a, const SeenLandmark& b) {
  return a.index == b.index && same(a.dist, b.dist) && same(a.dir, b.dir) && same(a.dist_chg, b.dist_chg) &&
         same(a.dir_chg, b.dir_chg);
}
bool same(const CloseLandmark& a, const CloseLandmark& b) {
  return a.goal == b.goal && same(a.dist, b.dist) && same(a.dir, b.dir);
}
bool same(const SeenLine& a, const SeenLine& b) { return a.index == b.index && same(a.dist, b.dist) && same(a.dir, b.dir); }
bool same(const SeenBall& a, const SeenBall& b) {
  return same(a.dist, b.dist) && same(a.dir, b.dir) && same(a.dist_chg, b.dist_chg) && same(a.dir_chg, b.dir_chg) &&
         a.close_form == b.close_form;
}
bool same(const SeenPlayer& a, const SeenPlayer& b) {
  return a.team == b.team && a.unum == b.unum && a.goalie == b.goalie && same(a.dist, b.dist) && same(a.dir, b.dir) &&
         same(a.dist_chg, b.dist_chg) && same(a.dir_chg, b.dir_chg) && same(a.body_dir, b.body_dir) &&
         same(a.head_dir, b.head_dir) && same(a.point_dir, b.point_dir) && a.tackling == b.tackling &&
         a.kicked == b.kicked && a.close_form == b.close_form;
}

template <class T>
bool sameList(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

bool same(const VisualObservation& a, const VisualObservation& b) {
  return a.time == b.time && sameList(a.landmarks, b.landmarks) && sameList(a.close_landmarks, b.close_landmarks) &&
         sameList(a.lines, b.lines) && a.ball.has_value() == b.ball.has_value() && (!a.ball || same(*a.ball, *b.ball)) &&
         sameList(a.players, b.players);
}

bool same(const BodySense& a, const BodySense& b) {
  return a.time == b.time && a.high_quality == b.high_quality && a.view_width == b.view_width &&
         same(a.stamina, b.stamina) && same(a.effort, b.effort) && same(a.capacity, b.capacity) &&
         same(a.speed, b.speed) && same(a.speed_dir, b.speed_dir) && same(a.head_angle, b.head_angle) &&
         a.kick_count == b.kick_count && a.dash_count == b.dash_count && a.turn_count == b.turn_count &&
         a.say_count == b.say_count && a.turn_neck_count == b.turn_neck_count && a.catch_count == b.catch_count &&
         a.move_count == b.move_count && a.change_view_count == b.change_view_count &&
         a.change_focus_count == b.change_focus_count && a.arm_movable == b.arm_movable &&
         a.arm_expires == b.arm_expires && a.pointto_count == b.pointto_count &&
         same(a.arm_target_dist, b.arm_target_dist) && same(a.arm_target_dir, b.arm_target_dir) &&
         a.attention_side == b.attention_side && a.attention_unum == b.attention_unum &&
         a.attention_count == b.attention_count && a.tackle_expires == b.tackle_expires &&
         a.tackle_count == b.tackle_count && a.collided_ball == b.collided_ball &&
         a.collided_player == b.collided_player && a.collided_post == b.collided_post &&
         a.foul_charged == b.foul_charged && a.card == b.card && same(a.focus_dist, b.focus_dist) &&
         same(a.focus_dir, b.focus_dir);
}

// The generic reading, as SensorParser does it without its fast paths.
template <class Message>
std::optional<Message> generic(sexp::Document& doc, std::string_view text, std::string_view head,
                               SensorMessage (*read)(sexp::Node)) {
  if (doc.parse(text)) return std::nullopt;
  const sexp::Node top = doc.top();
  if (!top.isList() || !top.first().isAtom() || top.head() != head) return std::nullopt;
  SensorMessage m = read(top);
  if (auto* out = std::get_if<Message>(&m)) return std::move(*out);
  return std::nullopt;
}

SensorMessage readSee(sexp::Node n) { return parseSee(n); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sexp::Document doc;
  static VisualObservation scanned_see;  // reused across inputs, as SensorParser reuses its spare see
  std::string_view text(reinterpret_cast<const char*>(data), size);
  while (!text.empty() && (text.back() == '\0' || text.back() == '\n')) text.remove_suffix(1);
  if (scanSee(text, scanned_see)) {
    const auto reference = generic<VisualObservation>(doc, text, "see", readSee);
    if (!reference || !same(scanned_see, *reference)) __builtin_trap();
  }
  BodySense scanned_body;
  if (scanSenseBody(text, scanned_body)) {
    const auto reference = generic<BodySense>(doc, text, "sense_body", parseSenseBody);
    if (!reference || !same(scanned_body, *reference)) __builtin_trap();
  }
  return 0;
}
