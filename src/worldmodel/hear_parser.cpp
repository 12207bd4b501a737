// Reader for (hear ...) in the protocol >= 8 forms (spec 8.1) and decoding of referee words (8.3).
#include <charconv>
#include <string>

#include "worldmodel/sensor_parser.h"

namespace pg {
namespace {

using sexp::Node;

std::optional<int> trailingNumber(std::string_view text, std::string_view prefix) {
  if (!text.starts_with(prefix)) return std::nullopt;
  const std::string_view digits = text.substr(prefix.size());
  int value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty()) return std::nullopt;
  return value;
}

// The message part of a hear: a quoted string, an atom (older servers), or a CLANG list (kept as is).
std::string messageText(const Node& n) {
  if (n.isString() || n.isAtom()) return std::string(n.text());
  return "(clang)";
}

}  // namespace

RefereeEvent decodeRefereeMessage(std::string_view word) {
  RefereeEvent event;
  if (auto mode = parsePlayMode(word)) {
    event.play_mode = *mode;
    return event;
  }
  for (const Side side : {Side::Left, Side::Right}) {
    const std::string s(1, sideChar(side));
    if (auto n = trailingNumber(word, "goal_" + s + "_")) {
      event.goal_side = side;
      event.goal_count = *n;
      event.play_mode = side == Side::Left ? PlayMode::GoalLeft : PlayMode::GoalRight;
      return event;
    }
    if (auto n = trailingNumber(word, "yellow_card_" + s + "_")) {
      event.card_side = side;
      event.card_unum = *n;
      event.card = Card::Yellow;
      return event;
    }
    if (auto n = trailingNumber(word, "red_card_" + s + "_")) {
      event.card_side = side;
      event.card_unum = *n;
      event.card = Card::Red;
      return event;
    }
  }
  return event;  // half_time, time_up, foul_l, goalie_catch_ball_l ...: the text says it
}

SensorMessage parseHear(sexp::Node message) {
  const auto time = message.child(1).toInt();
  if (!time) return MalformedMessage{"hear: missing time"};
  HearMessage out;
  out.time = static_cast<int>(*time);
  const Node second = message.child(2);
  if (!second.valid()) return MalformedMessage{"hear: no sender"};

  if (second.isAtom() && !second.toDouble()) {
    const std::string_view who = second.text();
    const Node rest = second.next();
    if (who == "referee") {
      if (!rest.isAtom()) return MalformedMessage{"hear: referee without a message"};
      out.sender = HearSender::Referee;
      out.text = std::string(rest.text());
      out.referee = decodeRefereeMessage(rest.text());
      return out;
    }
    if (who == "self") out.sender = HearSender::Self;
    else if (who == "online_coach_left") out.sender = HearSender::OnlineCoachLeft;
    else if (who == "online_coach_right") out.sender = HearSender::OnlineCoachRight;
    else if (who == "coach") out.sender = HearSender::Trainer;
    else if (who == "our" || who == "opp") {
      // (hear T our UNUM) / (hear T opp): partial ear, no message
      out.sender = who == "our" ? HearSender::Teammate : HearSender::Opponent;
      out.partial = true;
      if (who == "our") {
        const auto unum = rest.toInt();
        if (!unum) return MalformedMessage{"hear: partial teammate message without unum"};
        out.unum = static_cast<int>(*unum);
      }
      return out;
    } else {
      return MalformedMessage{"hear: unknown sender '" + std::string(who) + "'"};
    }
    if (!rest.valid()) return MalformedMessage{"hear: no message"};
    out.text = messageText(rest);
    return out;
  }

  // (hear T DIR our UNUM "MSG") / (hear T DIR opp "MSG")
  const auto dir = second.toDouble();
  if (!dir) return MalformedMessage{"hear: bad direction"};
  out.dir = *dir;
  const Node team = second.next();
  Node msg = team.next();
  if (team.text() == "our") {
    out.sender = HearSender::Teammate;
    const auto unum = msg.toInt();
    if (!unum) return MalformedMessage{"hear: teammate message without unum"};
    out.unum = static_cast<int>(*unum);
    msg = msg.next();
  } else if (team.text() == "opp") {
    out.sender = HearSender::Opponent;
  } else {
    return MalformedMessage{"hear: expected our/opp"};
  }
  if (!msg.valid()) return MalformedMessage{"hear: no message"};
  out.text = messageText(msg);
  return out;
}

}  // namespace pg
