// Dispatch of a datagram to the message readers, plus the small connection and parameter messages.
#include "worldmodel/sensor_parser.h"

#include <string>

#include "common/params/param_io.h"
#include "worldmodel/body_scanner.h"
#include "worldmodel/see_scanner.h"

namespace pg {
namespace {

using sexp::Node;

SensorMessage parseInit(const Node& message, bool reconnect) {
  InitReply out;
  out.reconnect = reconnect;
  const Node side = message.child(1);
  if (!side.isAtom() || side.text().size() != 1 || !sideFromChar(side.text()[0]))
    return MalformedMessage{std::string(message.head()) + ": bad side"};
  out.side = *sideFromChar(side.text()[0]);
  Node mode = side.next();
  if (!reconnect) {
    const auto unum = mode.toInt();
    if (!unum || *unum < 1 || *unum > 11) return MalformedMessage{"init: bad uniform number"};
    out.unum = static_cast<int>(*unum);
    mode = mode.next();
  }
  const auto pm = parsePlayMode(mode.text());
  if (!pm) return MalformedMessage{std::string(message.head()) + ": unknown play mode"};
  out.play_mode = *pm;
  return out;
}

SensorMessage parseChangePlayerType(const Node& message) {
  ChangePlayerType out;
  const auto unum = message.child(1).toInt();
  if (!unum || *unum < 1 || *unum > 11) return MalformedMessage{"change_player_type: bad unum"};
  out.unum = static_cast<int>(*unum);
  if (Node type = message.child(2); type.valid()) {
    const auto t = type.toInt();
    if (!t || *t < 0) return MalformedMessage{"change_player_type: bad type"};
    out.type = static_cast<int>(*t);
  }
  return out;
}

// The rest of a reply as text: "(error illegal_command_form)" -> "illegal_command_form".
std::string restText(const Node& message, std::string_view source) {
  const Node first = message.child(1);
  if (!first.valid()) return {};
  std::size_t begin = first.position();
  if (first.isString() && begin > 0) --begin;  // include the opening quote
  std::size_t end = source.rfind(')');
  if (end == std::string_view::npos || end < begin) end = source.size();
  return std::string(source.substr(begin, end - begin));
}

}  // namespace

double viewAngleDeg(ViewWidth width) {
  switch (width) {
    case ViewWidth::Narrow: return 60.0;
    case ViewWidth::Normal: return 120.0;
    case ViewWidth::Wide: return 180.0;
  }
  return 120.0;
}

std::string_view toString(ViewWidth width) {
  switch (width) {
    case ViewWidth::Narrow: return "narrow";
    case ViewWidth::Normal: return "normal";
    case ViewWidth::Wide: return "wide";
  }
  return "normal";
}

void SensorParser::recycle(SensorMessage&& used) {
  if (auto* see = std::get_if<VisualObservation>(&used)) spare_see_ = std::move(*see);
}

SensorMessage SensorParser::parse(std::string_view datagram) {
  while (!datagram.empty() && (datagram.back() == '\0' || datagram.back() == '\n')) datagram.remove_suffix(1);
  // Most datagrams are sees: read the plain ones in one pass, without the generic tree.
  if (datagram.starts_with("(see ") && scanSee(datagram, spare_see_)) return std::move(spare_see_);
  if (datagram.starts_with("(sense_body ")) {
    BodySense body;
    if (scanSenseBody(datagram, body)) return body;
  }
  if (auto error = document_.parse(datagram))
    return MalformedMessage{"unreadable message at byte " + std::to_string(error->position) + ": " +
                            std::string(error->reason)};
  const Node message = document_.top();
  if (!message.isList() || !message.first().isAtom()) return MalformedMessage{"message is not a named list"};
  const std::string_view head = message.head();

  if (head == "see") return parseSee(message, std::move(spare_see_));
  if (head == "sense_body") return parseSenseBody(message);
  if (head == "hear") return parseHear(message);
  if (head == "think") return ThinkMessage{};
  if (head == "init") {
    // A trainer or coach gets (init ok) / (init l ok); a player gets (init SIDE UNUM MODE).
    if (message.child(1).text() == "ok" || message.child(2).text() == "ok")
      return ServerReply{ServerReply::Kind::Ok, std::string(datagram)};
    return parseInit(message, false);
  }
  if (head == "reconnect") return parseInit(message, true);
  if (head == "change_player_type") return parseChangePlayerType(message);
  if (head == "server_param") {
    ServerParamMessage out;
    if (auto err = readServerParam(out.params, message, diagnostics_)) return MalformedMessage{*err};
    return out;
  }
  if (head == "player_param") {
    PlayerParamMessage out;
    if (auto err = readPlayerParam(out.params, message, diagnostics_)) return MalformedMessage{*err};
    return out;
  }
  if (head == "player_type") {
    PlayerTypeMessage out;
    if (auto err = readPlayerType(out.type, message, diagnostics_)) return MalformedMessage{*err};
    return out;
  }
  ServerReply reply;
  if (head == "ok") reply.kind = ServerReply::Kind::Ok;
  else if (head == "error") reply.kind = ServerReply::Kind::Error;
  else if (head == "warning") reply.kind = ServerReply::Kind::Warning;
  else if (head == "score") reply.kind = ServerReply::Kind::Score;
  reply.text = reply.kind == ServerReply::Kind::Other ? std::string(datagram) : restText(message, datagram);
  return reply;
}

}  // namespace pg
