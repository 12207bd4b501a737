// Reader for (sense_body TIME ...) in the v14-v19 grammar (spec 7). Entries are matched by name, so
// the v15 form (without change_focus / focus_point) and unknown future entries are accepted.
#include <string>

#include "worldmodel/sensor_parser.h"
#include "worldmodel/wire_number.h"

namespace pg {
namespace {

using sexp::Node;

struct BodyReader {
  BodySense& out;
  std::string error;

  bool fail(std::string what, const Node& at) {
    if (error.empty()) error = "sense_body: " + std::move(what) + " at byte " + std::to_string(at.position());
    return false;
  }
  bool number(const Node& n, double& target) {
    const auto v = n.isAtom() ? readWireNumber(n.text()) : std::nullopt;  // = n.toDouble(), faster
    if (!v) return fail("expected a number", n);
    target = *v;
    return true;
  }
  bool integer(const Node& n, int& target) {
    const auto v = n.toInt();
    if (!v) return fail("expected an integer", n);
    target = static_cast<int>(*v);
    return true;
  }
  // (name N) sub-entries of arm/tackle/foul/focus.
  bool subInteger(const Node& entry, std::string_view name, int& target) {
    for (Node c = entry.child(1); c.valid(); c = c.next())
      if (c.isList() && c.head() == name) return integer(c.child(1), target);
    return true;  // missing sub-entries keep their defaults
  }

  bool viewMode(const Node& e) {
    const std::string_view q = e.child(1).text(), w = e.child(2).text();
    if (q != "high" && q != "low") return fail("bad view quality", e);
    out.high_quality = q == "high";
    if (w == "narrow") out.view_width = ViewWidth::Narrow;
    else if (w == "normal") out.view_width = ViewWidth::Normal;
    else if (w == "wide") out.view_width = ViewWidth::Wide;
    else return fail("bad view width", e);
    return true;
  }
  bool arm(const Node& e) {
    for (Node c = e.child(1); c.valid(); c = c.next()) {
      if (!c.isList()) return fail("bad arm entry", c);
      if (c.head() == "target") {
        if (!number(c.child(1), out.arm_target_dist) || !number(c.child(2), out.arm_target_dir)) return false;
      }
    }
    return subInteger(e, "movable", out.arm_movable) && subInteger(e, "expires", out.arm_expires) &&
           subInteger(e, "count", out.pointto_count);
  }
  bool focus(const Node& e) {
    for (Node c = e.child(1); c.valid(); c = c.next()) {
      if (!c.isList() || c.head() != "target") continue;
      const Node side = c.child(1);
      if (side.text() == "none") continue;
      if (side.text().size() != 1 || !sideFromChar(side.text()[0])) return fail("bad focus side", side);
      out.attention_side = sideFromChar(side.text()[0]);
      if (!integer(c.child(2), out.attention_unum)) return false;
    }
    return subInteger(e, "count", out.attention_count);
  }
  bool collision(const Node& e) {
    for (Node c = e.child(1); c.valid(); c = c.next()) {
      if (c.isAtom() && c.text() == "none") continue;
      const std::string_view what = c.isList() ? c.head() : c.text();
      if (what == "ball") out.collided_ball = true;
      else if (what == "player") out.collided_player = true;
      else if (what == "post") out.collided_post = true;
      else return fail("bad collision entry", c);
    }
    return true;
  }
  bool foul(const Node& e) {
    for (Node c = e.child(1); c.valid(); c = c.next()) {
      if (!c.isList() || c.head() != "card") continue;
      const std::string_view card = c.child(1).text();
      if (card == "none") out.card = Card::None;
      else if (card == "yellow") out.card = Card::Yellow;
      else if (card == "red") out.card = Card::Red;
      else return fail("bad card", c);
    }
    return subInteger(e, "charged", out.foul_charged);
  }

  bool entry(const Node& e) {
    if (!e.isList() || !e.first().isAtom()) return fail("entry is not a named list", e);
    const std::string_view name = e.head();
    const Node a = e.child(1);
    if (name == "view_mode") return viewMode(e);
    if (name == "stamina")
      return number(a, out.stamina) && number(a.next(), out.effort) &&
             (!a.next().next().valid() || number(a.next().next(), out.capacity));
    if (name == "speed") return number(a, out.speed) && number(a.next(), out.speed_dir);
    if (name == "head_angle") return number(a, out.head_angle);
    if (name == "kick") return integer(a, out.kick_count);
    if (name == "dash") return integer(a, out.dash_count);
    if (name == "turn") return integer(a, out.turn_count);
    if (name == "say") return integer(a, out.say_count);
    if (name == "turn_neck") return integer(a, out.turn_neck_count);
    if (name == "catch") return integer(a, out.catch_count);
    if (name == "move") return integer(a, out.move_count);
    if (name == "change_view") return integer(a, out.change_view_count);
    if (name == "change_focus") return integer(a, out.change_focus_count);
    if (name == "arm") return arm(e);
    if (name == "focus") return focus(e);
    if (name == "tackle") return subInteger(e, "expires", out.tackle_expires) && subInteger(e, "count", out.tackle_count);
    if (name == "collision") return collision(e);
    if (name == "foul") return foul(e);
    if (name == "focus_point") return number(a, out.focus_dist) && number(a.next(), out.focus_dir);
    return true;  // a newer entry: ignore
  }
};

}  // namespace

SensorMessage parseSenseBody(sexp::Node message) {
  const auto time = message.child(1).toInt();
  if (!time) return MalformedMessage{"sense_body: missing time"};
  BodySense out;
  out.time = static_cast<int>(*time);
  BodyReader reader{out, {}};
  for (Node e = message.child(2); e.valid(); e = e.next())
    if (!reader.entry(e)) return MalformedMessage{reader.error};
  return out;
}

}  // namespace pg
