// Waits between referee transitions, checked against referee-sequence.log (real rcssserver, one
// scripted player). The fixture's header lists every referee message with the think count N and
// the hear time T; each scenario below rebuilds one situation in our simulator and must show the
// same N and T differences.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.h"

namespace pg::server::test {
namespace {

struct Said {
  int n = 0;  // think count (steps since the start)
  int t = 0;  // hear time
  std::string text;
};

std::vector<Said> recordedSequence() {
  std::ifstream in(dataPath("referee-sequence.log"));
  std::vector<Said> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#   N=", 0) != 0) continue;
    std::istringstream s(line.substr(1));
    std::string n, t;
    Said said;
    s >> n >> t >> said.text;
    said.n = std::stoi(n.substr(2));
    said.t = std::stoi(t.substr(2));
    out.push_back(said);
  }
  return out;
}

struct Delta {
  int n = -1, t = -1;
  bool operator==(const Delta&) const = default;
};
std::ostream& operator<<(std::ostream& o, const Delta& d) { return o << "{dN " << d.n << ", dT " << d.t << "}"; }

// From the first `from` message (after index `start`) to the next `to` message.
Delta deltaIn(const std::vector<Said>& seq, const std::string& from, const std::string& to, std::size_t start = 0) {
  for (std::size_t i = start; i < seq.size(); ++i) {
    if (seq[i].text != from) continue;
    for (std::size_t j = i + 1; j < seq.size(); ++j)
      if (seq[j].text == to) return {seq[j].n - seq[i].n, seq[j].t - seq[i].t};
    break;
  }
  return {};
}

std::size_t indexOf(const std::vector<Said>& seq, const std::string& text) {
  for (std::size_t i = 0; i < seq.size(); ++i)
    if (seq[i].text == text) return i;
  return seq.size();
}

// The fixture's game: half_time 110 s, one Alpha player and an idle Beta player at (50, 30).
class Scenario {
 public:
  Scenario() {
    ServerParam sp;
    sp.half_time = 110;
    sp.nr_extra_halfs = 0;
    sp.penalty_shoot_outs = false;  // as in the recording
    sim_ = std::make_unique<Simulation>(sp, fixturePlayerParams(false), 11, /*noise=*/false);
    sim_->connect("Alpha", false, 19);
    sim_->connect("Beta", false, 19);
    sim_->executePlayerCommands({Side::Right, 1}, "(move -50 -30)");
    sim_->startKickOff();
    collect();
  }
  Simulation& sim() { return *sim_; }
  PlayerState& alpha() { return sim_->mutableState().player({Side::Left, 1}); }
  void step(int n = 1) {
    for (int i = 0; i < n; ++i) {
      sim_->step();
      ++steps_;
      collect();
    }
  }
  // A message caused by a command is heard by the client after its think phase, so the fixture
  // files it under the next think count.
  void cmd(const char* text) {
    sim_->executePlayerCommands({Side::Left, 1}, text);
    collect(1);
  }
  void stepUntil(const std::string& text, int limit = 3000) {
    for (int i = 0; i < limit && !heard(text); ++i) step();
  }
  bool heard(const std::string& text) const {
    for (const Said& s : said_)
      if (s.text == text) return true;
    return false;
  }
  const std::vector<Said>& said() const { return said_; }
  void kickFrom(const Vec2& pos, const Vec2& ball, const char* kick) {
    alpha().pos = pos;
    alpha().vel.setZero();
    alpha().body = alpha().body_committed = 0;
    sim_->mutableState().ball = BallState{ball, Vec2(0, 0), Vec2(0, 0)};
    cmd(kick);
  }

 private:
  void collect(int think_offset = 0) {
    SimEvents ev = sim_->takeEvents();
    for (std::size_t i = 0; i < ev.referee.size(); ++i)
      said_.push_back({steps_ + think_offset, ev.referee_times[i], ev.referee[i]});
  }
  std::unique_ptr<Simulation> sim_;
  std::vector<Said> said_;
  int steps_ = 0;
};

const std::vector<Said>& fixture() {
  static const std::vector<Said> seq = recordedSequence();
  return seq;
}

TEST(RefereeSequenceFixture, HasTheRecordedMessages) {
  ASSERT_GE(fixture().size(), 40u);
  EXPECT_EQ(fixture().front().text, "kick_off_l");
  EXPECT_EQ(fixture().back().text, "time_over");
}

TEST(RefereeSequence, UntakenKickInIsDroppedAfterTheSameWait) {
  Scenario s;
  s.kickFrom(Vec2(-0.6, 0), Vec2(0, 0), "(kick 100 -90)");  // the kick-off is a shot over the touchline
  s.stepUntil("drop_ball");
  EXPECT_EQ(deltaIn(s.said(), "kick_in_r", "drop_ball"), deltaIn(fixture(), "kick_in_r", "drop_ball"));
}

TEST(RefereeSequence, UntakenGoalKickAndCornerKickAreDroppedAfterTheSameWait) {
  Scenario s;
  s.kickFrom(Vec2(-0.6, 0), Vec2(0, 0), "(kick 10 0)");
  s.step();
  s.kickFrom(Vec2(50, -25), Vec2(50.5, -25), "(kick 100 0)");  // over the right goal line, wide
  s.stepUntil("drop_ball");
  EXPECT_EQ(deltaIn(s.said(), "goal_kick_r", "drop_ball"), deltaIn(fixture(), "goal_kick_r", "drop_ball"));
  s.kickFrom(Vec2(-50, -25), Vec2(-50.5, -25), "(kick 100 180)");  // over the own goal line
  s.stepUntil("corner_kick_r");
  const std::size_t from = indexOf(s.said(), "corner_kick_r");
  s.step(150);
  EXPECT_EQ(deltaIn(s.said(), "corner_kick_r", "drop_ball", from), deltaIn(fixture(), "corner_kick_r", "drop_ball"));
}

TEST(RefereeSequence, GoalThenKickOffThenDropBallWaits) {
  Scenario s;
  s.kickFrom(Vec2(-0.6, 0), Vec2(0, 0), "(kick 10 0)");
  s.step();
  s.kickFrom(Vec2(45, 0), Vec2(45.5, 0), "(kick 100 0)");
  s.stepUntil("goal_l_1", 50);
  ASSERT_TRUE(s.heard("goal_l_1"));
  s.stepUntil("kick_off_r", 100);
  EXPECT_EQ(deltaIn(s.said(), "goal_l_1", "kick_off_r"), deltaIn(fixture(), "goal_l_1", "kick_off_r"));
  s.stepUntil("drop_ball", 200);
  EXPECT_EQ(deltaIn(s.said(), "kick_off_r", "drop_ball"), deltaIn(fixture(), "kick_off_r", "drop_ball"));
}

TEST(RefereeSequence, FreeKickFaultThenFreeKickThenDropBallThenBallStuck) {
  Scenario s;
  s.kickFrom(Vec2(-0.6, 0), Vec2(0, 0), "(kick 20 0)");
  s.step();
  s.cmd("(dash 100)");
  s.step();
  s.kickFrom(s.sim().state().ball.pos - Vec2(0.5, 0), s.sim().state().ball.pos, "(kick 20 0)");
  ASSERT_TRUE(s.heard("free_kick_fault_l"));
  s.alpha().pos = Vec2(-30, 20);  // out of the way, so the ball lies untouched
  s.stepUntil("free_kick_r", 100);
  const Delta fault = deltaIn(fixture(), "free_kick_fault_l", "free_kick_r");
  EXPECT_EQ(deltaIn(s.said(), "free_kick_fault_l", "free_kick_r"), fault);
  s.stepUntil("drop_ball", 200);
  EXPECT_EQ(deltaIn(s.said(), "free_kick_r", "drop_ball"), deltaIn(fixture(), "free_kick_r", "drop_ball"));
  // After that drop ball nobody plays: the ball-stuck rule drops it again.
  const std::size_t first_drop = indexOf(s.said(), "drop_ball");
  s.step(120);
  const std::size_t fixture_play_on = indexOf(fixture(), "free_kick_r") + 2;  // drop_ball, play_on
  EXPECT_EQ(deltaIn(s.said(), "play_on", "drop_ball", first_drop + 1), deltaIn(fixture(), "play_on", "drop_ball", fixture_play_on));
}

TEST(RefereeSequence, HalfTimeAndTimeUpAtTheSameTimes) {
  Scenario s;
  s.stepUntil("half_time");
  const auto half = fixture()[indexOf(fixture(), "half_time")];
  const auto mine = s.said()[indexOf(s.said(), "half_time")];
  EXPECT_EQ(mine.t, half.t);
  EXPECT_EQ(s.sim().state().game.play_mode, PlayMode::BeforeKickOff);
  s.sim().startKickOff();
  s.stepUntil("time_up");
  EXPECT_EQ(s.said()[indexOf(s.said(), "time_up")].t, fixture()[indexOf(fixture(), "time_up")].t);
  EXPECT_EQ(s.said().back().text, "time_over");
}

// One `cycle N time T pmode PM ball BX BY BVX BVY self X Y BODY ...` line of the fixture.
struct CycleLine {
  PlayMode mode = PlayMode::Unknown;
  int time = 0;
  Vec2 ball{0, 0}, self{0, 0};
};

CycleLine cycleLine(int n) {
  std::ifstream in(dataPath("referee-sequence.log"));
  std::string line;
  const std::string prefix = "cycle " + std::to_string(n) + " ";
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream s(line);
    std::string word, mode;
    CycleLine c;
    double bvx, bvy;
    s >> word >> word >> word >> c.time >> word >> mode >> word >> c.ball.x() >> c.ball.y() >> bvx >> bvy >> word >>
        c.self.x() >> c.self.y();
    c.mode = parsePlayMode(mode).value_or(PlayMode::Unknown);
    return c;
  }
  return {};
}

TEST(RefereeSequence, KickOffAfterAGoalPutsTheDefenderWhereTheRealServerDid) {
  const CycleLine before = cycleLine(707), after = cycleLine(708);
  ASSERT_EQ(before.mode, PlayMode::GoalLeft);
  ASSERT_EQ(after.mode, PlayMode::KickOffRight);
  Scenario s;
  s.kickFrom(Vec2(-0.6, 0), Vec2(0, 0), "(kick 10 0)");
  s.step();
  s.kickFrom(Vec2(45, 0), Vec2(45.5, 0), "(kick 100 0)");
  s.stepUntil("goal_l_1", 50);
  for (int i = 0; i < 50; ++i) s.step();
  ASSERT_EQ(s.sim().state().game.play_mode, PlayMode::GoalLeft);
  s.alpha().pos = before.self;
  s.alpha().vel.setZero();
  s.step();
  ASSERT_EQ(s.sim().state().game.play_mode, PlayMode::KickOffRight);
  EXPECT_NEAR(s.alpha().pos.x(), after.self.x(), 1e-3);
  EXPECT_NEAR(s.alpha().pos.y(), after.self.y(), 1e-3);
}

TEST(RefereeSequence, HalfTimePutsThePlayerOutOfTheCentreCircleAsTheRealServerDid) {
  const CycleLine before = cycleLine(1249), after = cycleLine(1250);
  ASSERT_EQ(after.mode, PlayMode::BeforeKickOff);
  Scenario s;
  s.sim().mutableState().game.play_mode = PlayMode::PlayOn;
  s.sim().mutableState().game.time = before.time;
  s.sim().mutableState().ball = BallState{before.ball, Vec2(0, 0), Vec2(0, 0)};
  s.alpha().pos = before.self;
  s.alpha().vel.setZero();
  s.step();
  EXPECT_EQ(s.sim().state().game.play_mode, PlayMode::BeforeKickOff);
  EXPECT_EQ(s.sim().state().game.time, after.time);
  EXPECT_EQ(s.sim().state().ball.pos, after.ball);
  EXPECT_NEAR(s.alpha().pos.x(), after.self.x(), 1e-3);
  EXPECT_NEAR(s.alpha().pos.y(), after.self.y(), 1e-3);
}

}  // namespace
}  // namespace pg::server::test
