#pragma once
// server::auto_mode (spec 9.1): before a kick-off, count kick_off_wait cycles once both teams are
// complete (or after half time), or at most connect_wait cycles while players are still missing,
// then kick off; after time_over count game_over_wait cycles and end the game.
#include <algorithm>

#include "common/params/server_param.h"
#include "common/protocol/play_mode.h"

namespace pg::server {

class AutoMode {
 public:
  enum class Action { None, KickOff, EndGame };

  explicit AutoMode(const ServerParam& sp)
      : enabled_(sp.auto_mode),
        kick_off_wait_(std::max(0, sp.kick_off_wait)),
        connect_wait_(std::max(0, sp.connect_wait)),
        game_over_wait_(std::max(0, sp.game_over_wait)),
        game_length_(sp.halfTimeCycles() * sp.nr_normal_halfs + sp.extraHalfTimeCycles() * sp.nr_extra_halfs) {
    reset();
  }

  // Once per simulator step, after the step.
  Action afterStep(PlayMode mode, int time, bool all_players_connected) {
    if (!enabled_) return Action::None;
    if (mode == PlayMode::BeforeKickOff && time < game_length_) {
      if (all_players_connected || time > 0) {
        if (kick_off_left_ > 0) --kick_off_left_;
      } else if (connect_left_ > 0) {
        --connect_left_;
      }
      if (kick_off_left_ <= 0 || connect_left_ <= 0) {
        reset();
        return Action::KickOff;
      }
    } else {
      kick_off_left_ = kick_off_wait_;
      connect_left_ = connect_wait_;
    }
    if (mode == PlayMode::TimeOver) {
      if (game_over_left_ > 0) --game_over_left_;
      if (game_over_left_ <= 0) return Action::EndGame;
    } else {
      game_over_left_ = game_over_wait_;
    }
    return Action::None;
  }

 private:
  void reset() {
    kick_off_left_ = kick_off_wait_;
    connect_left_ = connect_wait_;
    game_over_left_ = game_over_wait_;
  }

  bool enabled_;
  int kick_off_wait_, connect_wait_, game_over_wait_, game_length_;
  int kick_off_left_ = 0, connect_left_ = 0, game_over_left_ = 0;
};

}  // namespace pg::server
