#pragma once
// Applies parsed player commands to the world (spec section 3). One executor serves one datagram of
// one player; replies go into the CommandResult in the order the commands produced them.
#include "server/core/player_command.h"
#include "server/core/simulation.h"

namespace pg::server {

class CommandExecutor {
 public:
  CommandExecutor(Simulation& sim, PlayerId id, CommandResult& result) : sim_(sim), id_(id), result_(result) {}
  void operator()(const PlayerCommand& c);

 private:
  PlayerState& self() { return sim_.state_.player(id_); }
  const PlayerType& type() const { return sim_.typeOf(id_); }
  const ServerParam& sp() const { return sim_.sp_; }
  void reply(std::string text) { result_.replies.push_back(std::move(text)); }

  void dash(double power, double dir);
  void dashLeg(LegCommand& leg, double power, double dir);
  void turn(double moment);
  void turnNeck(double moment);
  void changeFocus(double dist, double dir);
  void kick(double power, double dir);
  void goalieCatch(double dir);
  void say(const std::string& text);
  void move(double x, double y);
  void changeView(int width, ViewQuality quality);
  void pointTo(bool on, double dist, double dir);
  void attentionTo(const PlayerCommand& c);
  void tackle(double angle, bool foul);
  void ear(const PlayerCommand& c);
  void synchSee();
  void score();
  double visibleAngle() const;

  Simulation& sim_;
  PlayerId id_;
  CommandResult& result_;
};

}  // namespace pg::server
