#include "server/sensors/coach_visual.h"

#include <cmath>

#include "common/geom/angle.h"
#include "server/core/wire_angles.h"

namespace pg::server {
namespace {

// rcssserver's long player name (PLAYER_NAME_FORMAT): no goalie mark, the team name unquoted.
void putLongPlayerName(const std::string& team, const PlayerState& p, MessageBuffer& out) {
  out.put("(player ").put(team).put(' ').putInt(p.id.unum).put(')');
}

// What a see_global shows after a player's angles (and pointing direction), by coach version.
struct PlayerMarks {
  bool tackle = false;           // v8+: " t" while tackling
  bool kick = false;             // v13+: " k" after a kick, when not tackling
  bool foul_and_cards = false;   // v14+: " f" while foul-charged, then " r" / " y" for a card
};

PlayerMarks seeGlobalMarks(double version) {
  return {version >= 8.0, version >= 13.0, version >= 14.0};
}

// rcssserver's SerializerCoachStdv14 shows " f" only for a player that is not pointing (its
// variant with a pointing direction has no foul branch); the card follows either way.
void putMarks(const PlayerState& p, const PlayerMarks& marks, bool pointing, MessageBuffer& out) {
  if (marks.tackle && p.tackling()) out.put(" t");
  else if (marks.kick && p.kickedLastCycle()) out.put(" k");
  else if (marks.foul_and_cards && !pointing && p.foul_charged_cycles > 0) out.put(" f");
  if (!marks.foul_and_cards) return;
  if (p.card == Card::Red) out.put(" r");
  else if (p.card == Card::Yellow) out.put(" y");
}

// rcssserver's VisualSenderCoachV1 (coach versions 1-6): long names, body and neck before velocity.
void putObjectsV1(const WorldState& world, const ServerParam& sp, std::optional<Side> viewer, MessageBuffer& out) {
  out.put(" ((goal r) 52.5 0) ((goal l) -52.5 0)");
  const BallState& b = world.ball;
  out.put(" ((ball)").spaceNumber(b.pos.x()).spaceNumber(b.pos.y()).spaceNumber(b.vel.x()).spaceNumber(b.vel.y()).put(')');
  for (const PlayerState& p : world.players) {
    if (!p.enabled) continue;
    out.put(" (");
    putLongPlayerName(shownTeamName(world, sp, p.id.side, viewer), p, out);
    out.spaceNumber(p.pos.x()).spaceNumber(p.pos.y());
    out.spaceInt(truncatedWireDegrees(p.body_committed)).spaceInt(truncatedWireDegrees(p.neck_committed));
    out.spaceNumber(p.vel.x()).spaceNumber(p.vel.y()).put(')');
  }
}

// Coach versions 7 and later: short names, velocity before body and neck; `with_pointing` adds the
// pointing direction (v8+), `marks` the flags after it.
void putObjects(const WorldState& world, const ServerParam& sp, std::optional<Side> viewer, bool with_pointing,
                const PlayerMarks& marks, MessageBuffer& out) {
  // Goals in rcssserver's field order: right, then left.
  out.put(" ((g r) 52.5 0) ((g l) -52.5 0)");
  const BallState& b = world.ball;
  out.put(" ((b)").spaceNumber(b.pos.x()).spaceNumber(b.pos.y()).spaceNumber(b.vel.x()).spaceNumber(b.vel.y()).put(')');
  for (const PlayerState& p : world.players) {
    if (!p.enabled) continue;
    out.put(" (");
    putShortPlayerName(shownTeamName(world, sp, p.id.side, viewer), p, out);
    out.spaceNumber(p.pos.x()).spaceNumber(p.pos.y()).spaceNumber(p.vel.x()).spaceNumber(p.vel.y());
    out.spaceInt(truncatedWireDegrees(p.body_committed)).spaceInt(truncatedWireDegrees(p.neck_committed));
    const bool pointing = with_pointing && p.arm.pointing(sp.point_to_duration);
    if (pointing) {
      const Vec2 rel = p.arm.target - p.pos;
      out.spaceInt(static_cast<int>(std::rint(normalizeDeg(std::atan2(rel.y(), rel.x()) * kDegPerRad))));
    }
    putMarks(p, marks, pointing, out);
    out.put(')');
  }
}

}  // namespace

const std::string& shownTeamName(const WorldState& world, const ServerParam& sp, Side team, std::optional<Side> viewer) {
  const std::string& fixed = team == Side::Left ? sp.fixed_teamname_l : sp.fixed_teamname_r;
  if (viewer && *viewer != team && !fixed.empty()) return fixed;
  return world.game.team_names[static_cast<std::size_t>(sideIndex(team))];
}

void buildSeeGlobal(const WorldState& world, const ServerParam& sp, MessageBuffer& out, double version,
                    std::optional<Side> viewer) {
  if (version < 7.0) {
    out.put("(see ").putInt(world.game.time);
    putObjectsV1(world, sp, viewer, out);
  } else {
    // rcssserver's coach visual families: 7 (neither pointing nor flags), 8-12 (pointing, " t"),
    // 13 (pointing, " t" or " k"), 14 and later (and " f", " r", " y").
    out.put("(see_global ").putInt(world.game.time);
    putObjects(world, sp, viewer, version >= 8.0, seeGlobalMarks(version), out);
  }
  out.put(')');
}

void buildCoachLook(const WorldState& world, const ServerParam& sp, MessageBuffer& out, double version,
                    std::optional<Side> viewer) {
  // The look sender is one family behind the visual one, and no serializer after 13 changed it.
  out.put("(ok look ").putInt(world.game.time);
  if (version < 7.0) putObjectsV1(world, sp, viewer, out);
  else putObjects(world, sp, viewer, version >= 13.0, PlayerMarks{version >= 13.0, false, false}, out);
  out.put(')');
}

void putShortPlayerName(const std::string& team, const PlayerState& p, MessageBuffer& out) {
  out.put("(p \"").put(team).put("\" ");
  out.putInt(p.id.unum);
  if (p.goalie) out.put(" goalie");
  out.put(')');
}

void buildCoachHearOfSay(const WorldState& world, const ServerParam& sp, const SayMessage& say, MessageBuffer& out,
                         double version, std::optional<Side> viewer) {
  const PlayerState& speaker = world.player(say.speaker);
  const std::string& team = shownTeamName(world, sp, speaker.id.side, viewer);
  out.put("(hear ").putInt(say.time).put(' ');
  if (version < 7.0) {
    putLongPlayerName(team, speaker, out);
    out.put(' ').put(say.text).put(')');
    return;
  }
  putShortPlayerName(team, speaker, out);
  out.put(" \"").put(say.text).put("\")");
}

}  // namespace pg::server
