#pragma once
// The commands a player sends in one cycle, and their wire form. They live in the world model
// (not in skills) because the model predicts its own motion from what was sent (recordCommand).
#include <optional>
#include <string>

#include "common/geom/vector2.h"
#include "worldmodel/sensor_messages.h"

namespace pg {

// One exclusive body command (only the first one per cycle takes effect on the server).
struct BodyCommand {
  enum class Kind { None, Dash, Turn, Kick, Catch, Move, Tackle } kind = Kind::None;
  double power = 0.0;  // dash/kick power, tackle angle (for Tackle), moment (for Turn)
  double dir = 0.0;    // dash/kick/catch direction relative to the body
  Vec2 target = Vec2::Zero();  // Move: own-frame position
  bool foul = false;           // Tackle: intentional foul

  static BodyCommand none() { return {}; }
  static BodyCommand dash(double power, double dir = 0.0) { return {Kind::Dash, power, dir, Vec2::Zero(), false}; }
  static BodyCommand turn(double moment) { return {Kind::Turn, moment, 0.0, Vec2::Zero(), false}; }
  static BodyCommand kick(double power, double dir) { return {Kind::Kick, power, dir, Vec2::Zero(), false}; }
  static BodyCommand catchBall(double dir) { return {Kind::Catch, 0.0, dir, Vec2::Zero(), false}; }
  static BodyCommand move(const Vec2& pos) { return {Kind::Move, 0.0, 0.0, pos, false}; }
  static BodyCommand tackle(double angle, bool foul = false) { return {Kind::Tackle, angle, 0.0, Vec2::Zero(), foul}; }
  bool empty() const { return kind == Kind::None; }
  std::string toWire() const;  // "(dash 100 0)" etc.; empty for None
  void appendWire(std::string& out) const;  // the same, appended (no allocation once `out` has room)
};

// Everything for one cycle. turn_neck is relative to the body; it may be combined with any body command.
struct CommandSet {
  BodyCommand body;
  std::optional<double> turn_neck;
  std::optional<ViewWidth> change_view;
  std::optional<std::string> say;  // <= say_msg_size (10) characters from the allowed set
  std::optional<Vec2> pointto;     // (dist, dir) relative to the head; x = dist, y = dir
  bool pointto_off = false;

  // The datagram body without "(done)": "(dash 100 0)(turn_neck 30)(change_view narrow)".
  std::string toWire() const;
  void appendWire(std::string& out) const;  // the same, appended (the player reuses one buffer)
};

// Formats a number the way the server accepts it: printf's "%.4f" without trailing zeros and
// point (no "5." form, no exponent), "0" for -0 and for non-finite values.
std::string formatWireNumber(double value);
void appendWireNumber(std::string& out, double value);

}  // namespace pg
