#pragma once
// Player skills: each returns the command(s) to send this cycle, computed from the world model.
// They never send anything themselves, and never change the model (the agent reports what it sent
// with WorldModel::recordCommand). All positions are in the team's own frame.
#include <optional>

#include "skills/kick_planner.h"
#include "skills/uva_interception_point.h"
#include "worldmodel/command.h"
#include "worldmodel/world_model.h"

namespace pg::skills {

// Stamina the dash skills will not go below (just above the effort/recovery decay threshold 2400).
struct StaminaBudget {
  double reserve = 2600.0;
  static StaminaBudget unlimited() { return {0.0}; }
};

// ---- moving ----
// Turn moment that turns the body by `angle` at the current speed (inertia compensated, clamped).
double turnMomentFor(double angle_deg, const Self& self, const ServerParam& sp);
BodyCommand turnBodyTo(const WorldModel& wm, const Vec2& target);
// Dash power limited so that stamina stays above the reserve (0 if already below).
double dashPowerWithinBudget(const Self& self, double wanted, const StaminaBudget& budget);
// Turn towards `target` if off by more than the tolerated angle, else dash (slower when close).
// Returns an empty command when already within `tolerance` metres. turn_angle > 0: turn whenever the
// target is off by more than that many degrees (UvA's moveToPos with player_when_to_turn); 0: the
// default rule (15 degrees, more when close), a small error being dashed off sideways.
BodyCommand dashTo(const WorldModel& wm, const Vec2& target, double tolerance = 0.5, double max_power = 100.0,
                   const StaminaBudget& budget = {}, double turn_angle = 0.0);
// (move X Y) before kick-off; X is kept inside our half.
BodyCommand moveBeforeKickOff(const Vec2& position);

// ---- ball ----
// Run to the earliest reachable point of the ball's path (kick range counts as reached).
BodyCommand intercept(const WorldModel& wm, const StaminaBudget& budget = {}, double max_power = 100.0);
// First kick of a plan that sends the ball towards `target` with speed `speed` (clamped to ball_speed_max).
// At our own set play (kick-off, free kick ...) it plans a single kick: a second touch would be a fault.
// A multi-kick plan only completes if the same kick is asked for again on the following cycles.
BodyCommand kickTo(const WorldModel& wm, const Vec2& target, double speed, int max_kicks = 3);
// The whole plan behind kickTo (empty when the ball is not kickable): steps.size() == 1 means the ball
// leaves with this cycle's kick; final_vel is the planned ball velocity.
KickPlan planKick(const WorldModel& wm, const Vec2& target, double speed, int max_kicks = 3);
// Ball first speed for a pass over `distance` that arrives with at most `arrival_speed`.
double passSpeed(double distance, const ServerParam& sp, double arrival_speed = 1.0);
// Where to play a pass to a (possibly moving) receiver: its position in the cycles the ball needs,
// moved a little forward (towards +x) when no opponent is near that point.
Vec2 leadPassTarget(const WorldModel& wm, const Player& receiver);
// How a pass is kicked: the speed the ball should have when it reaches the receiver, and whether it is
// played ahead of a moving receiver (our own pass) or to where the receiver is now (UvA's directPass).
struct PassKick {
  double end_speed = 1.0;
  bool lead = true;
};
// max_kicks: the kicks the plan may take from now (a plan continued from the last cycle has fewer left).
BodyCommand passTo(const WorldModel& wm, const Player& receiver, int max_kicks = 3, const PassKick& kick = {});
BodyCommand passToPoint(const WorldModel& wm, const Vec2& point, int max_kicks = 3, const PassKick& kick = {});
// Kick the ball a short way ahead towards `toward`, bent away from the nearest opponent; when the
// ball is not kickable, go after it.
BodyCommand dribble(const WorldModel& wm, const Vec2& toward, const StaminaBudget& budget = {});
// Shoot at `target` with the highest speed the kick planner reaches.
BodyCommand shoot(const WorldModel& wm, const Vec2& target, int max_kicks = 3);
// Best point in the opponent goal mouth: the one farthest from their goalie (or from the nearest opponent).
Vec2 shootTarget(const WorldModel& wm);

// ---- goalie ----
// A catch command if the ball is catchable now (goalie, play on, ball in our penalty area and reach).
std::optional<BodyCommand> goalieCatch(const WorldModel& wm);
// After a catch: kick the ball out towards `target` at full speed.
BodyCommand goalieKickOut(const WorldModel& wm, const Vec2& target, int max_kicks = 3);

// ---- looking ----
// Turn on the spot to find the ball when its confidence is low.
BodyCommand searchBall(const WorldModel& wm);
struct LookCommands {
  std::optional<double> turn_neck;
  std::optional<ViewWidth> change_view;
};
// Keep the head on the ball (and the play around it), given the body command of this cycle: the neck
// angle is chosen relative to the body after that command, within [-90, 90]. While the ball rests at
// our feet (sensed anyway within visible_distance) the head sweeps the play ahead instead; while the
// ball is unsure the neck scans left/centre/right. Narrow view when the ball is close, seen and in
// front, wide while it is lost, normal otherwise.
LookCommands lookAtBallAndPlay(const WorldModel& wm, const BodyCommand& body_this_cycle);
// body + the look commands in one set.
CommandSet withLook(const WorldModel& wm, const BodyCommand& body);

// ---- UvA Trilearn Base 2003's own skills (uva_skills.cpp; base-team profiles uva2003*) ----
// BasicPlayer::kickTo: one kick decided afresh every cycle. The velocity that reaches `target` with
// `end_speed` left; beyond ball_speed_max a full-power kick along the line if the ball would leave
// faster than when_to_kick * ball_accel_max (player_when_to_kick 0.9 in UvA's player.conf), else the
// ball is stopped (freezeBall) or put in front of the body (kickBallCloseToBody) for the next cycle.
BodyCommand uvaKickTo(const WorldModel& wm, const Vec2& target, double end_speed, double when_to_kick = 0.9);
// BasicPlayer::intercept (WorldModel::predictCommandToInterceptBall): to the interception point UvA
// chooses (uva_interception_point.h: its first reachable point, or the point of the cycle before
// while that still qualifies; kept in `memory` from one call to the next, none when null), UvA's
// way: turn only when the body line misses the point by more than 0.9-3 kickable distances (more
// when far), else one dash along the body with the power that arrives just in time
// (getPowerForDash over the intercept's cycles); at the point, turn to body angle 0. With
// close_part (field players; interceptClose), when that point is under 3 cycles away: a turn to the
// wanted heading (+x, at the goal when far up front) if the ball still comes within reach, one dash
// into reach when an opponent is within 3 m. max_power < max_dash_power: every dash at that power
// (deMeer5's tired chase).
BodyCommand uvaIntercept(const WorldModel& wm, bool close_part = true, double max_power = 100.0,
                         UvaInterceptMemory* memory = nullptr);
// BasicPlayer::interceptCloseGoalie, its first rule: one dash along the body line (backwards when
// the server's min_dash_power allows it) that brings the ball's next position within catch reach.
std::optional<BodyCommand> uvaGoalieInterceptClose(const WorldModel& wm);
// BasicPlayer::turnNeckToObject(OBJECT_BALL): the head on the ball's next position, given the body
// command of this cycle; no change_view (UvA keeps the normal view in play). align_with_body:
// alignNeckWithBody (while searching the ball, before kick-off).
LookCommands uvaLookAtBall(const WorldModel& wm, const BodyCommand& body_this_cycle, bool align_with_body = false);

}  // namespace pg::skills
