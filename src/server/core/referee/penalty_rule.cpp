#include "server/core/referee/penalty_rule.h"

#include <cmath>

#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

constexpr double kHalfLength = ServerParam::kPitchLength * 0.5;
constexpr double kHalfWidth = ServerParam::kPitchWidth * 0.5;
constexpr double kCentreCircle = 9.15;  // kick-off clear distance

double sign(Side s) { return s == Side::Left ? -1.0 : 1.0; }  // x direction of that side's goal
Side other(Side s) { return s == Side::Left ? Side::Right : Side::Left; }
char letter(Side s) { return s == Side::Left ? 'l' : 'r'; }

PlayMode forSide(Side s, PlayMode left, PlayMode right) { return s == Side::Left ? left : right; }

bool isSetup(PlayMode pm) { return pm == PlayMode::PenaltySetupLeft || pm == PlayMode::PenaltySetupRight; }
bool isReady(PlayMode pm) { return pm == PlayMode::PenaltyReadyLeft || pm == PlayMode::PenaltyReadyRight; }
bool isTaken(PlayMode pm) { return pm == PlayMode::PenaltyTakenLeft || pm == PlayMode::PenaltyTakenRight; }
bool isOutcome(PlayMode pm) {
  return pm == PlayMode::PenaltyMissLeft || pm == PlayMode::PenaltyMissRight || pm == PlayMode::PenaltyScoreLeft ||
         pm == PlayMode::PenaltyScoreRight;
}

// The point of the circle (centre, radius) nearest to `p`.
Vec2 nearestEdge(const Vec2& centre, double radius, const Vec2& p) {
  const Vec2 d = p - centre;
  if (d.norm() == 0.0) return centre + Vec2(radius, 0.0);
  return centre + d.normalized() * radius;
}

void moveTo(PlayerState& p, const Vec2& pos) {
  p.pos = pos;
  p.vel.setZero();
  p.accel.setZero();
}

}  // namespace

bool isPenaltyShootOutMode(PlayMode pm) { return isSetup(pm) || isReady(pm) || isTaken(pm) || isOutcome(pm); }

void PenaltyRule::analyse() {
  startShootOut();
  analyseShootOut();
  prev_ball_pos_ = sim_.state().ball.pos;
}

void PenaltyRule::startShootOut() {
  const ServerParam& sp = sim_.serverParam();
  const GameState& g = sim_.state().game;
  if (started_ || !sp.penalty_shoot_outs || g.play_mode == PlayMode::BeforeKickOff || g.score[0] != g.score[1]) return;
  const bool no_time_limit = sp.half_time < 0 && sp.nr_normal_halfs + sp.nr_extra_halfs == 0;
  const bool time_is_up = sp.half_time >= 0 && g.time >= sp.normalTimeCycles() + sp.extraHalfTimeCycles() * sp.nr_extra_halfs;
  if (!no_time_limit && !time_is_up) return;
  started_ = true;
  goal_side_ = sim_.uniform(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
  sim_.clearBallCatcher();
  sim_.announce(std::string("penalty_onfield_") + letter(goal_side_));
  // nextKick() switches sides, so the side drawn here kicks second.
  taker_ = sim_.uniform(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
  // The keeper of the team not defending its own goal here is brought close to the penalty goal.
  const Side keeper_side = other(goal_side_);
  for (PlayerState& p : sim_.mutableState().players)
    if (p.enabled && p.id.side == keeper_side && p.goalie) moveTo(p, Vec2(sign(goal_side_) * (kHalfLength - 10.0), 10.0));
  nextKick();
}

void PenaltyRule::analyseShootOut() {
  const PlayMode pm = sim_.state().game.play_mode;
  if (!isPenaltyShootOutMode(pm)) return;
  if (time_over_) {
    sim_.changePlayMode(PlayMode::TimeOver);
    return;
  }
  bool left_ok = positionsCorrect(Side::Left);
  bool right_ok = positionsCorrect(Side::Right);
  if (sim_.serverParam().pen_coach_moves_players && (isReady(pm) || isTaken(pm))) {
    if (!left_ok) placePlayers(Side::Left);
    if (!right_ok) placePlayers(Side::Right);
    left_ok = right_ok = true;
  }
  if (timer_ == 0) handleTimeout(left_ok, right_ok);
  else if (timer_ > 0) handleTimer(left_ok, right_ok);
}

void PenaltyRule::handleTimeout(bool left_ok, bool right_ok) {
  const PlayMode pm = sim_.state().game.play_mode;
  if (sim_.serverParam().pen_coach_moves_players && isSetup(pm)) {
    if (!left_ok) placePlayers(Side::Left);
    if (!right_ok) placePlayers(Side::Right);
    left_ok = right_ok = true;
  }
  if (isOutcome(pm)) {
    nextKick();
  } else if (left_ok && right_ok) {
    if (isSetup(pm)) sim_.changePlayMode(forSide(taker_, PlayMode::PenaltyReadyLeft, PlayMode::PenaltyReadyRight));
    else missed(pm == PlayMode::PenaltyTakenLeft || pm == PlayMode::PenaltyReadyLeft ? Side::Left : Side::Right);
  } else {
    const bool taker_ok = taker_ == Side::Left ? left_ok : right_ok;
    foul(taker_ok ? other(taker_) : taker_);
  }
}

void PenaltyRule::handleTimer(bool left_ok, bool right_ok) {
  const PlayMode pm = sim_.state().game.play_mode;
  --timer_;
  if (isOutcome(pm)) {
    sim_.placeBall(taker_, sim_.state().ball.pos);  // the ball stays where it is
    return;
  }
  if (left_ok && right_ok) {
    const Vec2 ball = sim_.state().ball.pos;
    if (crossedGoalLine()) {
      if (isTaken(pm)) scored(taker_);
      sim_.placeBall(goal_side_, sim_.state().ball.pos);
    } else if (std::fabs(ball.x()) > kHalfLength + sim_.serverParam().ball_size ||
               std::fabs(ball.y()) > kHalfWidth + sim_.serverParam().ball_size) {
      sim_.placeBall(goal_side_, ball);
      if (isTaken(pm)) missed(taker_);
    }
  } else if (isReady(pm) || isTaken(pm)) {
    // Only reached with pen_coach_moves_players off (otherwise the players were placed above).
    const bool taker_ok = taker_ == Side::Left ? left_ok : right_ok;
    foul(taker_ok ? other(taker_) : taker_);
  }
}

void PenaltyRule::ballCaught(PlayerId goalie) {
  const PlayMode pm = sim_.state().game.play_mode;
  if (!isPenaltyShootOutMode(pm)) return;
  if (isTaken(pm)) {
    if (goalie.side == taker_) foul(taker_);  // the kicking team's own keeper
    else if (!inPenaltyArea(goal_side_, sim_.state().ball.pos, sim_.serverParam().ball_size)) foul(other(taker_));
    else missed(taker_);  // a legal save
  } else if (isReady(pm)) {
    foul(goalie.side);
  }
  sim_.placeBall(std::nullopt, sim_.state().ball.pos);
}

void PenaltyRule::kickTaken(PlayerId kicker, double) {
  const PlayMode pm = sim_.state().game.play_mode;
  if (!isPenaltyShootOutMode(pm)) return;
  const PlayerState& k = sim_.state().player(kicker);
  if (sim_.state().ball_holder) {
    // kicked while the keeper holds the ball: nothing to judge
  } else if (isSetup(pm)) {
    foul(kicker.side);
  } else if (!sim_.serverParam().pen_allow_mult_kicks && isTaken(pm) && kicker.side == taker_) {
    foul(taker_);
  } else if (isReady(pm) || isTaken(pm)) {
    if (isReady(pm) && kicker.side == taker_ && takenBy(taker_).count(kicker.unum) > 0) foul(taker_);  // kicked before
    else if (last_taker_ && last_taker_->side == taker_ && !(*last_taker_ == kicker)) foul(taker_);   // a second player
    else if (kicker.side != taker_ && !k.goalie) foul(other(taker_));  // a defending field player
    else last_taker_ = kicker;
  }
  const PlayMode now = sim_.state().game.play_mode;
  if (now == PlayMode::PenaltyReadyLeft || now == PlayMode::PenaltyReadyRight) {
    const Side s = now == PlayMode::PenaltyReadyLeft ? Side::Left : Side::Right;
    std::set<int>& taken = takenBy(s);
    taken.insert(kicker.unum);
    if (static_cast<int>(taken.size()) == kTeamSize) taken.clear();
    sim_.changePlayMode(forSide(s, PlayMode::PenaltyTakenLeft, PlayMode::PenaltyTakenRight));
  } else if (!isTaken(now)) {
    sim_.placeBall(goal_side_, sim_.state().ball.pos);  // a kick that was not allowed does not move the ball
  }
}

void PenaltyRule::tackleTaken(PlayerId tackler, double accel, bool foul_tackle) {
  const PlayMode pm = sim_.state().game.play_mode;
  if (!isPenaltyShootOutMode(pm) || isOutcome(pm)) return;
  if (foul_tackle) foul(tackler.side == taker_ ? taker_ : other(taker_));
  else kickTaken(tackler, accel);
}

void PenaltyRule::playModeChange(PlayMode mode) {
  if (!isPenaltyShootOutMode(sim_.state().game.play_mode)) return;
  const ServerParam& sp = sim_.serverParam();
  if (isSetup(mode)) {
    last_taker_.reset();
    timer_ = sp.pen_setup_wait;
  } else if (isReady(mode)) {
    last_taker_.reset();
    timer_ = sp.pen_ready_wait;
  } else if (isTaken(mode)) {
    timer_ = sp.pen_taken_wait;
  } else if (isOutcome(mode)) {
    last_taker_.reset();
    timer_ = sp.pen_before_setup_wait;
  } else {
    last_taker_.reset();
  }
}

void PenaltyRule::nextKick() {
  taker_ = other(taker_);
  sim_.clearBallCatcher();
  sim_.placeBall(forSide(taker_, PlayMode::PenaltySetupLeft, PlayMode::PenaltySetupRight), std::nullopt,
                 Vec2(sign(goal_side_) * (kHalfLength - sim_.serverParam().pen_dist_x), 0.0));
}

void PenaltyRule::scored(Side side) {
  sim_.changePlayMode(forSide(side, PlayMode::PenaltyScoreLeft, PlayMode::PenaltyScoreRight));
  ++sim_.mutableState().game.penalty_score[static_cast<std::size_t>(sideIndex(side))];
  ++kicks_taken_;
  checkResult();
}

void PenaltyRule::missed(Side side) {
  sim_.changePlayMode(forSide(side, PlayMode::PenaltyMissLeft, PlayMode::PenaltyMissRight));
  ++kicks_taken_;
  ++sim_.mutableState().game.penalty_miss[static_cast<std::size_t>(sideIndex(side))];
  checkResult();
}

// A foul by the kicking side is a miss; one by the defending side a goal for the kicker.
void PenaltyRule::foul(Side side) {
  sim_.announce(std::string("penalty_foul_") + letter(side));
  if (side == taker_) missed(side);
  else scored(other(side));
}

void PenaltyRule::checkResult() {
  const ServerParam& sp = sim_.serverParam();
  GameState& g = sim_.mutableState().game;
  const int left = g.penalty_score[0], right = g.penalty_score[1];
  if (kicks_taken_ > 2 * (sp.pen_max_extra_kicks + sp.pen_nr_kicks)) {
    if (sp.pen_random_winner) {
      const Side winner = sim_.uniform(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
      sim_.announce(std::string("penalty_winner_") + letter(winner));
      g.penalty_winner = winner;
    } else {
      sim_.announce("penalty_draw");
    }
    time_over_ = true;
  } else if (kicks_taken_ > 2 * sp.pen_nr_kicks) {
    if (kicks_taken_ % 2 == 0 && left != right) {
      sim_.announce(left > right ? "penalty_winner_l" : "penalty_winner_r");
      time_over_ = true;
    }
  } else {
    // Can the side behind still draw level with the kicks it has left?
    const int rounds_left = sp.pen_nr_kicks - kicks_taken_ / 2;
    int left_max = left + rounds_left, right_max = right + rounds_left;
    if (kicks_taken_ % 2 == 1) (taker_ == Side::Left ? left_max : right_max) -= 1;
    if (left_max < right) {
      sim_.announce("penalty_winner_r");
      sim_.changePlayMode(PlayMode::TimeOver);  // at once (rcssserver does so for this side only)
    } else if (right_max < left) {
      sim_.announce("penalty_winner_l");
      time_over_ = true;
    }
  }
}

bool PenaltyRule::positionsCorrect(Side side) const {
  const PlayMode pm = sim_.state().game.play_mode;
  if (isOutcome(pm)) return true;
  const WorldState& w = sim_.state();
  int outside = 0;
  const PlayerState* outside_player = nullptr;
  const PlayerState* goalie = nullptr;
  for (const PlayerState& p : w.players) {
    if (!p.enabled || p.id.side != side) continue;
    if (p.goalie) {
      goalie = &p;
      continue;
    }
    if (p.pos.norm() > kCentreCircle - sim_.typeOf(p.id).player_size) {
      ++outside;
      outside_player = &p;
    }
  }
  if (!goalie) return false;
  bool ok = true;
  const Vec2 keeper = goalie->pos;
  if (side == taker_) {
    if (outside == 0) {
      // the keeper takes the kick: it must be at the ball in the setup
      if (isSetup(pm) && (keeper - w.ball.pos).norm() <= 2.0) outside_player = goalie;
    } else if (std::fabs(keeper.x()) < kHalfLength - 1.5 || std::fabs(keeper.y()) < ServerParam::kPenaltyAreaWidth * 0.5 - 1.5) {
      ok = false;  // the kicking side's keeper waits off the pitch beside the goal
    } else if (outside > 1) {
      ok = false;
    } else if (isSetup(pm) && outside == 1 && outside_player && (outside_player->pos - w.ball.pos).norm() > 2.0) {
      ok = false;  // the taker must be at the ball
    }
  } else {
    if (!isTaken(pm) && (std::fabs(keeper.x()) < kHalfLength - sim_.serverParam().pen_max_goalie_dist_x ||
                         std::fabs(keeper.y()) > sim_.serverParam().goal_width * 0.5))
      ok = false;  // the defending keeper stands on its goal line
    if (outside != 0) ok = false;
  }
  if (ok && outside_player && isSetup(pm) && side == taker_ && takenBy(side).count(outside_player->id.unum) > 0)
    ok = false;  // this player has already taken a kick
  return ok;
}

void PenaltyRule::placePlayers(Side side) {
  if (side == taker_) placeTakerTeam();
  else placeDefendingTeam();
}

void PenaltyRule::placeTakerTeam() {
  const bool taken = isTaken(sim_.state().game.play_mode);
  const std::optional<PlayerId> taker = last_taker_ ? last_taker_ : candidateTaker();
  const Vec2 ball = sim_.state().ball.pos;
  const double x = sign(goal_side_) * (kHalfLength + 2.0);
  for (PlayerState& p : sim_.mutableState().players) {
    if (!p.enabled || p.id.side != taker_) continue;
    if (taker && p.id == *taker) {
      if (!taken && (p.pos - ball).norm() > 2.0) moveTo(p, nearestEdge(ball, 2.0, p.pos));
    } else if (p.goalie) {
      const Vec2 wait(x, p.pos.y() > 0.0 ? 25.0 : -25.0);
      if ((p.pos - wait).norm() > 2.0) moveTo(p, nearestEdge(wait, 2.0, p.pos));
    } else {
      const double r = kCentreCircle - sim_.typeOf(p.id).player_size;
      if (p.pos.norm() > r) moveTo(p, nearestEdge(Vec2(0.0, 0.0), r, p.pos));
    }
  }
}

void PenaltyRule::placeDefendingTeam() {
  const bool taken = isTaken(sim_.state().game.play_mode);
  const double line = sign(goal_side_) * (kHalfLength - sim_.serverParam().pen_max_goalie_dist_x);
  for (PlayerState& p : sim_.mutableState().players) {
    if (!p.enabled || p.id.side == taker_) continue;
    if (p.goalie) {
      if (taken) continue;
      if (goal_side_ == Side::Left && p.pos.x() - line > 0.0) moveTo(p, Vec2(line - 1.5, 0.0));
      if (goal_side_ == Side::Right && p.pos.x() - line < 0.0) moveTo(p, Vec2(line + 1.5, 0.0));
    } else {
      const double r = kCentreCircle - sim_.typeOf(p.id).player_size;
      if (p.pos.norm() > r) moveTo(p, nearestEdge(Vec2(0.0, 0.0), r, p.pos));
    }
  }
}

// The kicking side's field player nearest to the ball that has not kicked yet (else its keeper).
std::optional<PlayerId> PenaltyRule::candidateTaker() const {
  std::optional<PlayerId> best, keeper;
  double best_d = 1e300;
  for (const PlayerState& p : sim_.state().players) {
    if (!p.enabled || p.id.side != taker_ || takenBy(taker_).count(p.id.unum) > 0) continue;
    if (p.goalie) {
      keeper = p.id;
      continue;
    }
    const double d = (p.pos - sim_.state().ball.pos).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = p.id;
    }
  }
  return best ? best : keeper;
}

// The ball crossed the penalty goal's line between the posts during the last step.
bool PenaltyRule::crossedGoalLine() const {
  const ServerParam& sp = sim_.serverParam();
  const Vec2 ball = sim_.state().ball.pos, prev = prev_ball_pos_;
  const double line = kHalfLength + sp.ball_size;
  const double mouth = sp.goal_width * 0.5 + ServerParam::kGoalPostRadius;
  if (prev.x() == ball.x() || std::fabs(ball.x()) <= line || std::fabs(prev.x()) > line) return false;
  if ((goal_side_ == Side::Left) != (ball.x() < 0.0)) return false;
  if (std::fabs(prev.y()) > mouth && std::fabs(prev.x()) > kHalfLength) return false;
  const double gradient = (ball.y() - prev.y()) / (ball.x() - prev.x());
  const double y = prev.y() + gradient * (sign(goal_side_) * line - prev.x());
  return std::fabs(y) <= mouth;
}

}  // namespace pg::server
