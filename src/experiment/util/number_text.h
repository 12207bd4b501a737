#pragma once
// Numbers as the reports print them.
#include <cstdio>
#include <string>

namespace pg::experiment {

// `value` with `digits` digits after the point ("%.*f").
inline std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// "37 %" of part / whole, "-" when there is no whole.
inline std::string percentOf(long part, long whole) {
  return whole > 0 ? fixed(100.0 * static_cast<double>(part) / static_cast<double>(whole), 0) + " %" : "-";
}

}  // namespace pg::experiment
