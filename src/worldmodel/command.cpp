#include "worldmodel/command.h"

#include <charconv>
#include <cmath>

namespace pg {

void appendWireNumber(std::string& out, double value) {
  if (!std::isfinite(value)) value = 0.0;
  // std::to_chars with a precision gives exactly printf's "%.4f", without its locale and
  // varargs machinery (this runs for every number of every command the team sends).
  char buffer[400];  // enough for any finite double in fixed notation
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 4);
  std::string_view text(buffer, error == std::errc() ? static_cast<std::size_t>(end - buffer) : 0);
  // Trim trailing zeros and a bare point: the server rejects "5." and needs no "5.0000".
  while (!text.empty() && text.back() == '0') text.remove_suffix(1);
  if (!text.empty() && text.back() == '.') text.remove_suffix(1);
  if (text == "-0" || text.empty()) text = "0";
  out.append(text);
}

std::string formatWireNumber(double value) {
  std::string text;
  appendWireNumber(text, value);
  return text;
}

void BodyCommand::appendWire(std::string& out) const {
  const auto n = [&out](double v) { appendWireNumber(out, v); };
  switch (kind) {
    case Kind::None: return;
    case Kind::Dash: out += "(dash "; n(power); out += ' '; n(dir); break;
    case Kind::Turn: out += "(turn "; n(power); break;
    case Kind::Kick: out += "(kick "; n(power); out += ' '; n(dir); break;
    case Kind::Catch: out += "(catch "; n(dir); break;
    case Kind::Move: out += "(move "; n(target.x()); out += ' '; n(target.y()); break;
    case Kind::Tackle: out += "(tackle "; n(power); if (foul) out += " on"; break;
  }
  out += ')';
}

std::string BodyCommand::toWire() const {
  std::string out;
  appendWire(out);
  return out;
}

void CommandSet::appendWire(std::string& out) const {
  body.appendWire(out);
  if (turn_neck) {
    out += "(turn_neck ";
    appendWireNumber(out, *turn_neck);
    out += ')';
  }
  if (change_view) {
    out += "(change_view ";
    out += toString(*change_view);
    out += ')';
  }
  if (say) {
    out += "(say \"";
    out += *say;
    out += "\")";
  }
  if (pointto_off) {
    out += "(pointto off)";
  } else if (pointto) {
    out += "(pointto ";
    appendWireNumber(out, pointto->x());
    out += ' ';
    appendWireNumber(out, pointto->y());
    out += ')';
  }
}

std::string CommandSet::toWire() const {
  std::string out;
  appendWire(out);
  return out;
}

}  // namespace pg
