#include "common/params/param_table.h"

#include <cstdio>

#include "common/sexp/sexp_reader.h"

namespace pg::param_text {

std::optional<int> toInt(std::string_view text) {
  const auto v = sexp::parseInt(text);
  if (!v || *v < INT32_MIN || *v > INT32_MAX) return std::nullopt;
  return static_cast<int>(*v);
}

std::optional<double> toDouble(std::string_view text) { return sexp::parseDouble(text); }

std::optional<bool> toBool(std::string_view text) {
  if (text == "1" || text == "true" || text == "on") return true;
  if (text == "0" || text == "false" || text == "off") return false;
  return std::nullopt;
}

std::string fromDouble(double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%g", v);
  return std::string(buf, static_cast<std::size_t>(n));
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string_view unquoted(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

}  // namespace pg::param_text
