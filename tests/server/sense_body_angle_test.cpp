// sense_body angles are printed as the real server prints them: it keeps body and neck in radians and
// truncates rad * 180/pi, so a 30 degree neck reads 29. Checked against both real traces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "server/core/simulation.h"
#include "server/sensors/body_sensor.h"

namespace pg::server {
namespace {

std::string fixture(const std::string& name) { return std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/" + name; }

// "(speed S D) (head_angle H)" of a sense_body text.
std::string angleFields(const std::string& sense_body) {
  const auto from = sense_body.find("(speed ");
  const auto to = sense_body.find(" (kick ");
  return from == std::string::npos || to == std::string::npos ? "" : sense_body.substr(from, to - from);
}

std::string senseBody(const Simulation& sim, PlayerId id) {
  MessageBuffer out;
  buildSenseBody(sim.state(), sim.serverParam(), id, out);
  return std::string(out.view());
}

// Connection 1 of session-v19.log before the kick-off: moves, then (turn_neck 30), three change_views.
// Neither move nor turn_neck has noise, so every sense_body until the (turn 90) must match in full.
TEST(SenseBodyAngles, TurnNeck30ReadsAs29LikeTheSessionTrace) {
  std::ifstream in(fixture("session-v19.log"));
  std::vector<std::string> commands, expected;
  bool started = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("send (init", 0) == 0) started = true;
    if (!started) continue;
    if (line.rfind("send (", 0) == 0 && line.find("(init") == std::string::npos) commands.push_back(line.substr(5));
    if (line.rfind("recv ", 0) == 0 && line.find(" (sense_body ") != std::string::npos && !commands.empty() &&
        expected.size() < commands.size())
      expected.push_back(line.substr(line.find(' ', 5) + 1));
    if (commands.size() == 7 && expected.size() == 7) break;  // up to (change_view normal)
  }
  ASSERT_EQ(expected.size(), 7u);
  EXPECT_NE(expected[3].find("(head_angle 29)"), std::string::npos);

  Simulation sim(ServerParam{}, PlayerParam{}, 1, /*noise=*/false);
  const auto c = sim.connect("Alpha", false, 19.0);
  ASSERT_TRUE(c.ok());
  for (std::size_t k = 0; k < commands.size(); ++k) {
    sim.executePlayerCommands(*c.player, commands[k]);
    sim.step();
    EXPECT_EQ(senseBody(sim, *c.player), expected[k]) << "after " << commands[k];
  }
}

// physics-noise-off-raw.log experiment b2: from rest, body 0, (dash 100 -45) reads (speed 0.17 -44):
// the velocity's components differ in the last bit, so its direction is just above -45 degrees.
TEST(SenseBodyAngles, DiagonalDashFromRestReadsLikeTheRealServer) {
  Simulation sim(ServerParam{}, PlayerParam{}, 1, /*noise=*/false);
  const PlayerId id = *sim.connect("Alpha", false, 19.0).player;
  sim.executeTrainerCommand("(move (player Alpha 1) -40 0 0 0 0)");
  sim.executeTrainerCommand("(change_mode play_on)");
  sim.executePlayerCommands(id, "(dash 100 -45)");
  sim.step();
  EXPECT_EQ(angleFields(senseBody(sim, id)), "(speed 0.17 -44) (head_angle 0)");
}

struct FullstateSelf {
  double vx = 0, vy = 0, body = 0, neck = 0;
};

// physics-noise-off-raw.log: every sense_body of player 1 against the angles of the fullstate sent in
// the same cycle (turns, turn_neck clamps at +-90, moving player).
TEST(SenseBodyAngles, EverySenseBodyOfTheNoiseFreeTraceMatchesItsFullstate) {
  std::ifstream in(fixture("physics-noise-off-raw.log"));
  std::map<int, std::string> sense_bodies;
  std::map<int, FullstateSelf> fullstates;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("recv ", 0) != 0) continue;
    const std::string text = line.substr(line.find(' ', 5) + 1);
    int time = 0;
    if (std::sscanf(text.c_str(), "(sense_body %d", &time) == 1) sense_bodies[time] = text;
    if (std::sscanf(text.c_str(), "(fullstate %d", &time) == 1) {
      const auto at = text.find("((p l 1 ");
      if (at == std::string::npos) continue;
      const auto close = text.find(") ", at);
      FullstateSelf s;
      double x = 0, y = 0;
      if (std::sscanf(text.c_str() + close + 1, "%lf %lf %lf %lf %lf %lf", &x, &y, &s.vx, &s.vy, &s.body, &s.neck) == 6)
        fullstates[time] = s;
    }
  }
  Simulation sim(ServerParam{}, PlayerParam{}, 1, /*noise=*/false);
  const PlayerId id = *sim.connect("Alpha", false, 19.0).player;
  int compared = 0, non_integer_neck = 0, ambiguous = 0;
  for (const auto& [time, text] : sense_bodies) {
    const auto fs = fullstates.find(time);
    if (fs == fullstates.end()) continue;
    PlayerState& p = sim.mutableState().player(id);
    p.vel = Vec2(fs->second.vx, fs->second.vy);
    p.body_committed = fs->second.body;
    p.neck_committed = fs->second.neck;
    sim.mutableState().game.time = time;
    if (fs->second.neck != 0.0) ++non_integer_neck;
    // The fullstate has 6 significant digits: a moving player whose speed direction lies within 1e-3
    // degrees of an integer cannot be rebuilt exactly enough to know which side the server truncated.
    if (p.vel.x() != 0.0 && p.vel.y() != 0.0) {
      const double dir = std::atan2(p.vel.y(), p.vel.x()) * 180.0 / std::numbers::pi - p.body_committed - p.neck_committed;
      if (std::abs(dir - std::round(dir)) < 1e-3) {
        ++ambiguous;
        continue;
      }
    }
    EXPECT_EQ(angleFields(senseBody(sim, id)), angleFields(text)) << "time " << time;
    ++compared;
  }
  EXPECT_GT(compared, 600);
  EXPECT_GT(non_integer_neck, 10);
  EXPECT_LT(ambiguous, 200);
}

}  // namespace
}  // namespace pg::server
