#pragma once
// Penalty shoot-outs (spec 9.1; rcssserver's PenaltyRef). With server::penalty_shoot_outs on, a game
// still drawn when the last extra half (or normal time, without extra halves) ends goes to
// penalties: "penalty_onfield_l|r" names the goal used, the other team's goalie is brought near it,
// and the teams alternate kicks: penalty_setup (taker at the ball, everybody else in the centre
// circle, the keeper on the goal line) -> penalty_ready -> penalty_taken on the kick -> penalty_score
// or penalty_miss -> the other team's setup. Wrong positions, kicks by the wrong player, a second
// kick (pen_allow_mult_kicks off) and catches outside the area are fouls ("penalty_foul_l|r") that
// count as a miss for the taker's side or a goal against the defending side. After pen_nr_kicks each
// the first difference after a pair of kicks wins ("penalty_winner_l|r"); one that can no longer be
// caught up ends it early; after pen_max_extra_kicks more without a winner it is "penalty_draw" (or a
// coin toss with pen_random_winner). Then time_over.
#include <optional>
#include <set>

#include "server/core/referee/rule.h"

namespace pg::server {

bool isPenaltyShootOutMode(PlayMode pm);

class PenaltyRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  bool activeInPenaltyShootOut() const override { return true; }
  void analyse() override;
  void kickTaken(PlayerId kicker, double accel) override;
  void tackleTaken(PlayerId tackler, double accel, bool foul) override;
  void ballCaught(PlayerId goalie) override;
  void ballPunched(PlayerId goalie) override { ballCaught(goalie); }
  void playModeChange(PlayMode mode) override;

 private:
  void startShootOut();
  void analyseShootOut();
  void handleTimeout(bool left_ok, bool right_ok);
  void handleTimer(bool left_ok, bool right_ok);
  void nextKick();  // rcssserver's penalty_init: the other side's setup
  void scored(Side side);
  void missed(Side side);
  void foul(Side side);
  void checkResult();
  bool positionsCorrect(Side side) const;
  void placePlayers(Side side);
  void placeTakerTeam();
  void placeDefendingTeam();
  std::optional<PlayerId> candidateTaker() const;
  bool crossedGoalLine() const;
  std::set<int>& takenBy(Side side) { return side == Side::Left ? taken_left_ : taken_right_; }
  const std::set<int>& takenBy(Side side) const { return side == Side::Left ? taken_left_ : taken_right_; }

  bool started_ = false;
  bool time_over_ = false;
  int timer_ = -1;
  int kicks_taken_ = 0;
  Side goal_side_ = Side::Left;  // the goal all kicks go to
  Side taker_ = Side::Left;      // the side taking the current kick
  std::optional<PlayerId> last_taker_;
  std::set<int> taken_left_, taken_right_;
  Vec2 prev_ball_pos_{0.0, 0.0};
};

}  // namespace pg::server
