#include "worldmodel/command.h"

#include <cmath>
#include <cstdio>

namespace pg {

std::string formatWireNumber(double value) {
  if (!std::isfinite(value)) value = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4f", value);
  std::string text(buffer);
  // Trim trailing zeros and a bare point: the server rejects "5." and needs no "5.0000".
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  if (text == "-0" || text.empty()) text = "0";
  return text;
}

std::string BodyCommand::toWire() const {
  const auto n = formatWireNumber;
  switch (kind) {
    case Kind::None: return {};
    case Kind::Dash: return "(dash " + n(power) + " " + n(dir) + ")";
    case Kind::Turn: return "(turn " + n(power) + ")";
    case Kind::Kick: return "(kick " + n(power) + " " + n(dir) + ")";
    case Kind::Catch: return "(catch " + n(dir) + ")";
    case Kind::Move: return "(move " + n(target.x()) + " " + n(target.y()) + ")";
    case Kind::Tackle: return "(tackle " + n(power) + (foul ? " on)" : ")");
  }
  return {};
}

std::string CommandSet::toWire() const {
  std::string out = body.toWire();
  if (turn_neck) out += "(turn_neck " + formatWireNumber(*turn_neck) + ")";
  if (change_view) out += "(change_view " + std::string(toString(*change_view)) + ")";
  if (say) out += "(say \"" + *say + "\")";
  if (pointto_off) out += "(pointto off)";
  else if (pointto) out += "(pointto " + formatWireNumber(pointto->x()) + " " + formatWireNumber(pointto->y()) + ")";
  return out;
}

}  // namespace pg
