// Reader for (see TIME OBJ*) in the v13-v19 high-quality grammar (spec 6.1).
#include <algorithm>
#include <array>
#include <string>

#include "common/field/landmarks.h"
#include "worldmodel/see_scanner.h"
#include "worldmodel/sensor_parser.h"

namespace pg {
namespace {

using sexp::Node;

MalformedMessage malformed(std::string what, const Node& at) {
  return MalformedMessage{"see: " + std::move(what) + " at byte " + std::to_string(at.position())};
}

// Joins the atoms of a name list such as (f r t 10) into "f r t 10" without heap use.
std::optional<std::string_view> joinedName(const Node& name, std::array<char, 32>& buffer) {
  std::size_t used = 0;
  for (Node part : name) {
    if (!part.isAtom()) return std::nullopt;
    const std::string_view t = part.text();
    if (used + t.size() + 1 > buffer.size()) return std::nullopt;
    if (used > 0) buffer[used++] = ' ';
    for (char c : t) buffer[used++] = c;
  }
  return std::string_view(buffer.data(), used);
}

// The numbers after an object's name, and the trailing flag atoms.
struct ObjectValues {
  std::array<double, 8> number{};
  int count = 0;
  bool tackling = false;
  bool kicked = false;
};

std::optional<ObjectValues> readValues(Node first_value) {
  ObjectValues v;
  for (Node n = first_value; n.valid(); n = n.next()) {
    if (auto d = n.toDouble()) {
      if (v.count >= static_cast<int>(v.number.size())) return std::nullopt;
      v.number[static_cast<std::size_t>(v.count++)] = *d;
    } else if (n.isAtom() && n.text() == "t") {
      v.tackling = true;
    } else if (n.isAtom() && n.text() == "k") {
      v.kicked = true;
    } else {
      return std::nullopt;
    }
  }
  return v;
}

// A low-quality see gives only DIR; we keep dist = -1 so users can skip it.
void distDir(const ObjectValues& v, double& dist, double& dir) {
  if (v.count == 1) {
    dist = -1.0;
    dir = v.number[0];
  } else {
    dist = v.number[0];
    dir = v.number[1];
  }
}

std::optional<MalformedMessage> readPlayer(const Node& name, const ObjectValues& v, bool close, VisualObservation& out) {
  SeenPlayer p;
  p.close_form = close;
  if (Node team = name.child(1); team.valid()) {
    if (!team.isString() && !team.isAtom()) return malformed("bad team name", name);
    p.team = std::string(team.text());
    if (Node unum = team.next(); unum.valid()) {
      const auto u = unum.toInt();
      if (!u || *u < 1 || *u > 11) return malformed("bad uniform number", unum);
      p.unum = static_cast<int>(*u);
      if (Node g = unum.next(); g.valid()) {
        if (g.text() != "goalie") return malformed("unexpected player name part", g);
        p.goalie = true;
      }
    }
  }
  if (v.count < 1) return malformed("player without values", name);
  distDir(v, p.dist, p.dir);
  p.tackling = v.tackling;
  p.kicked = v.kicked && !v.tackling;
  switch (v.count) {
    case 1: case 2: break;
    case 3: p.point_dir = v.number[2]; break;
    case 4: p.dist_chg = v.number[2]; p.dir_chg = v.number[3]; break;
    case 6: case 7:
      p.dist_chg = v.number[2];
      p.dir_chg = v.number[3];
      p.body_dir = v.number[4];
      p.head_dir = v.number[5];
      if (v.count == 7) p.point_dir = v.number[6];
      break;
    default: return malformed("player with " + std::to_string(v.count) + " values", name);
  }
  out.players.push_back(std::move(p));
  return std::nullopt;
}

std::optional<MalformedMessage> readObject(const Node& object, VisualObservation& out, int& landmark_hint) {
  if (!object.isList() || object.size() < 2) return malformed("object is not a list", object);
  const Node name = object.first();
  if (!name.isList() || !name.first().isAtom()) return malformed("object without a name", object);
  const auto values = readValues(name.next());
  if (!values || values->count < 1) return malformed("bad object values", object);
  const std::string_view kind = name.head();

  if (kind == "p" || kind == "P") return readPlayer(name, *values, kind == "P", out);
  if (kind == "b" || kind == "B") {
    SeenBall b;
    b.close_form = kind == "B";
    distDir(*values, b.dist, b.dir);
    if (values->count >= 4) {
      b.dist_chg = values->number[2];
      b.dir_chg = values->number[3];
    }
    out.ball = b;
    return std::nullopt;
  }
  if (kind == "F" || kind == "G") {
    CloseLandmark c;
    c.goal = kind == "G";
    distDir(*values, c.dist, c.dir);
    out.close_landmarks.push_back(c);
    return std::nullopt;
  }
  std::array<char, 32> buffer{};
  const auto joined = joinedName(name, buffer);
  if (!joined) return malformed("bad object name", name);
  if (kind == "l") {
    const auto index = fieldLineIndex(*joined);
    if (!index) return malformed("unknown line", name);
    SeenLine l;
    l.index = *index;
    distDir(*values, l.dist, l.dir);
    out.lines.push_back(l);
    return std::nullopt;
  }
  if (kind == "f" || kind == "g") {
    const auto index = landmarkIndexFrom(*joined, landmark_hint);
    if (!index) return malformed("unknown landmark", name);
    SeenLandmark f;
    f.index = *index;
    distDir(*values, f.dist, f.dir);
    if (values->count >= 4) {
      f.dist_chg = values->number[2];
      f.dir_chg = values->number[3];
    }
    out.landmarks.push_back(f);
    return std::nullopt;
  }
  return malformed("unknown object kind", name);
}

}  // namespace

SensorMessage parseSee(sexp::Node message) { return parseSee(message, VisualObservation{}); }

SensorMessage parseSee(sexp::Node message, VisualObservation&& reuse) {
  const auto time = message.child(1).toInt();
  if (!time) return MalformedMessage{"see: missing time"};
  VisualObservation out = std::move(reuse);
  out.time = static_cast<int>(*time);
  out.landmarks.clear();
  out.close_landmarks.clear();
  out.lines.clear();
  out.ball.reset();
  out.players.clear();
  // One allocation per list at most (a see holds up to ~60 objects), none when `reuse` had room.
  const std::size_t objects = message.size() > 2 ? message.size() - 2 : 0;
  out.landmarks.reserve(objects);
  out.players.reserve(std::min<std::size_t>(objects, 22));
  int landmark_hint = 0;
  for (Node object = message.child(2); object.valid(); object = object.next())
    if (auto error = readObject(object, out, landmark_hint)) return *error;
  return out;
}

}  // namespace pg
