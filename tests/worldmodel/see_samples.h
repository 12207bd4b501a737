#pragma once
// The see-samples.log fixture: each see with the true state from the comments before it.
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "fixture_lines.h"

namespace pg::test {

struct SeeSample {
  double x = 0, y = 0, body = 0, neck = 0, head = 0, vx = 0, vy = 0;
  double ball_x = 0, ball_y = 0;
  std::string see;
};

inline double field(const std::string& text, const std::string& name) {
  std::smatch m;
  const std::regex re("(^|[ (])" + name + "=(-?[0-9.e+-]+)");
  if (!std::regex_search(text, m, re)) return 0.0;
  return std::stod(m[2]);
}

inline std::vector<SeeSample> readSeeSamples() {
  std::vector<SeeSample> out;
  SeeSample current;
  for (const auto& line : readLines("see-samples.log")) {
    if (line.starts_with("# sample")) {
      current = SeeSample{};
      current.x = field(line, "x");
      current.y = field(line, "y");
      current.body = field(line, "body");
      current.neck = field(line, "neck");
      current.head = field(line, "head");
      current.vx = field(line, "vx");
      current.vy = field(line, "vy");
    } else if (line.starts_with("#   others")) {
      const auto ball = line.substr(line.find("ball"));
      current.ball_x = field(ball, "x");
      current.ball_y = field(ball, "y");
    } else if (line.starts_with("(see")) {
      current.see = line;
      out.push_back(current);
    }
  }
  return out;
}

}  // namespace pg::test
