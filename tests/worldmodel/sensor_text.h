#pragma once
// Helpers shared by the sensor reader tests: the text of a captured line, and a see as comparable text.
#include <cstdio>
#include <optional>
#include <string>

#include "worldmodel/sensor_parser.h"

namespace pg::test {

// "recv2 47414 (see ...)" -> "(see ...)"
inline std::string recvText(const std::string& line) {
  const auto first_space = line.find(' ');
  const auto second_space = line.find(' ', first_space + 1);
  return line.substr(second_space + 1);
}

// Everything a see says, as text, to compare two readings of it (numbers bit for bit, as hex floats).
inline std::string describe(const VisualObservation& v) {
  std::string out = std::to_string(v.time);
  const auto num = [&out](double d) {
    char text[40];
    std::snprintf(text, sizeof text, " %a", d);
    out += text;
  };
  const auto opt = [&](const std::optional<double>& d) { d ? num(*d) : void(out += " -"); };
  for (const auto& f : v.landmarks) { out += " F" + std::to_string(f.index); num(f.dist); num(f.dir); opt(f.dist_chg); opt(f.dir_chg); }
  for (const auto& c : v.close_landmarks) { out += c.goal ? " G" : " C"; num(c.dist); num(c.dir); }
  for (const auto& l : v.lines) { out += " L" + std::to_string(l.index); num(l.dist); num(l.dir); }
  if (v.ball) { out += " B"; num(v.ball->dist); num(v.ball->dir); opt(v.ball->dist_chg); opt(v.ball->dir_chg); }
  for (const auto& p : v.players) {
    out += " P" + p.team + "/" + std::to_string(p.unum) + (p.goalie ? "g" : "") + (p.kicked ? "k" : "") +
           (p.tackling ? "t" : "") + (p.close_form ? "c" : "");
    num(p.dist); num(p.dir); opt(p.dist_chg); opt(p.dir_chg); opt(p.body_dir); opt(p.head_dir); opt(p.point_dir);
  }
  return out;
}

}  // namespace pg::test
