// Fidelity oracle: replays every experiment block of physics-noise-off.log (real rcssserver 19, all
// noise off) from its first row and compares every following row.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "physics_fixture.h"
#include "test_support.h"

namespace pg::server::test {
namespace {

const std::vector<PhysicsBlock>& blocks() {
  static const std::vector<PhysicsBlock> all = loadPhysicsBlocks(dataPath("physics-noise-off.log"));
  return all;
}

// Values are printed with 6 significant digits.
bool near(double actual, double expected) { return std::fabs(actual - expected) <= 1e-5 * std::fabs(expected) + 2e-6; }
bool nearAngle(double actual, double expected) {
  return std::fabs(normalizeDeg(actual - expected)) <= 1e-5 * std::fabs(expected) + 2e-5;
}

void setUp(Simulation& sim, const PhysicsRow& r) {
  WorldState& ws = sim.mutableState();
  PlayerState& p = ws.player({Side::Left, 1});
  p.pos = Vec2(r.x, r.y);
  p.vel = Vec2(r.vx, r.vy);
  p.accel.setZero();
  p.body = p.body_committed = r.body;
  p.neck = p.neck_committed = r.neck;
  p.stamina = r.stamina;
  p.effort = r.effort;
  p.recovery = r.recovery;
  p.capacity = r.capacity;
  p.slots = CommandSlots{};
  p.counters = CommandCounters{};
  PlayerState& p2 = ws.player({Side::Left, 2});
  p2.pos = r.has_p2 ? Vec2(r.p2x, r.p2y) : Vec2(-20, 37);
  p2.vel = r.has_p2 ? Vec2(r.p2vx, r.p2vy) : Vec2(0, 0);
  p2.accel.setZero();
  if (r.has_p2) p2.body = p2.body_committed = 180;
  ws.ball = BallState{Vec2(r.bx, r.by), Vec2(r.bvx, r.bvy), Vec2(0, 0)};
  ws.game.time = r.t;
}

// Empty when the state matches the row, otherwise a description of the first differences.
std::string compare(const Simulation& sim, const PhysicsRow& first, const PhysicsRow& r) {
  const WorldState& ws = sim.state();
  const PlayerState& p = ws.player({Side::Left, 1});
  std::ostringstream out;
  auto check = [&](const char* name, double actual, double expected, bool angle = false) {
    if (!(angle ? nearAngle(actual, expected) : near(actual, expected)))
      out << name << " " << actual << " != " << expected << "; ";
  };
  check("x", p.pos.x(), r.x);
  check("y", p.pos.y(), r.y);
  check("vx", p.vel.x(), r.vx);
  check("vy", p.vel.y(), r.vy);
  check("body", p.body_committed, r.body, true);
  check("neck", p.neck_committed, r.neck, true);
  check("stamina", p.stamina, r.stamina);
  check("effort", p.effort, r.effort);
  check("recovery", p.recovery, r.recovery);
  check("capacity", p.capacity, r.capacity);
  check("bx", ws.ball.pos.x(), r.bx);
  check("by", ws.ball.pos.y(), r.by);
  check("bvx", ws.ball.vel.x(), r.bvx);
  check("bvy", ws.ball.vel.y(), r.bvy);
  check("nkick", p.counters.kick, r.nkick - first.nkick);
  check("ndash", p.counters.dash, r.ndash - first.ndash);
  check("nturn", p.counters.turn, r.nturn - first.nturn);
  const bool k_expected = r.flags.find('k') != std::string::npos;
  if (p.kickedLastCycle() != k_expected) out << "k flag " << p.kickedLastCycle() << "; ";
  if (r.has_p2) {
    const PlayerState& p2 = ws.player({Side::Left, 2});
    check("p2x", p2.pos.x(), r.p2x);
    check("p2y", p2.pos.y(), r.p2y);
    check("p2vx", p2.vel.x(), r.p2vx);
    check("p2vy", p2.vel.y(), r.p2vy);
  }
  return out.str();
}

class PhysicsReplay : public ::testing::TestWithParam<std::size_t> {};

TEST_P(PhysicsReplay, MatchesRealServerRowByRow) {
  const PhysicsBlock& block = blocks().at(GetParam());
  SCOPED_TRACE("experiment " + block.name);
  ASSERT_GE(block.rows.size(), 2u);
  auto sim = makeTrainerGame();
  setUp(*sim, block.rows.front());
  for (std::size_t i = 0; i + 1 < block.rows.size(); ++i) {
    const PhysicsRow& row = block.rows[i];
    if (row.cmd != "-") {
      const CommandResult res = sim->executePlayerCommands({Side::Left, 1}, row.cmd);
      ASSERT_TRUE(res.replies.empty()) << row.cmd << " -> " << res.replies.front();
    }
    sim->step();
    const std::string diff = compare(*sim, block.rows.front(), block.rows[i + 1]);
    ASSERT_TRUE(diff.empty()) << "row t=" << block.rows[i + 1].t << " after '" << row.cmd << "': " << diff;
  }
}

TEST(PhysicsReplayFixture, HasFortyBlocks) { EXPECT_EQ(blocks().size(), 40u); }

std::string blockName(const ::testing::TestParamInfo<std::size_t>& info) {
  std::string name = blocks().at(info.param).name;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return std::to_string(info.param) + "_" + name;
}

INSTANTIATE_TEST_SUITE_P(AllBlocks, PhysicsReplay, ::testing::Range<std::size_t>(0, 40), blockName);

}  // namespace
}  // namespace pg::server::test
