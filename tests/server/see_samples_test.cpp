// Generates `see` for the true states recorded with the real rcssserver (see-samples.log) and compares
// with what it sent. Entries whose information fades at random (20 m < noisy distance < 40 m: flag,
// ball and player motion info, player unum) are compared on their deterministic part only.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "server/sensors/visual_sensor.h"

namespace pg::server {
namespace {

struct Sample {
  int number = 0;
  bool moving = false;
  std::map<std::string, double> self;
  std::string width;
  Vec2 ball{0, 0}, ball_vel{0, 0};
  PlayerState mate, opponent;
  std::string see;
};

double field(const std::string& text, const std::string& key) {
  const std::regex re("(?:^|[\\s|])" + key + "=(-?[0-9.e+-]+)");
  std::smatch m;
  if (!std::regex_search(text, m, re)) throw std::runtime_error("no " + key + " in " + text);
  return std::stod(m[1]);
}

std::vector<Sample> loadSamples() {
  std::ifstream in(std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/see-samples.log");
  std::vector<Sample> out;
  std::string line;
  Sample cur;
  while (std::getline(in, line)) {
    if (line.rfind("# sample ", 0) == 0) {
      cur = Sample{};
      cur.number = std::stoi(line.substr(9));
      cur.moving = line.find("(moving") != std::string::npos;
      for (const char* k : {"x", "y", "body", "neck", "vx", "vy"}) cur.self[k] = field(line, k);
      const auto w = line.find("view=");
      cur.width = line.substr(w + 5, line.find(' ', w) - w - 5);
    } else if (line.rfind("#   others", 0) == 0) {
      const auto a = line.find("| Alpha 2"), b = line.find("| Beta 1");
      const std::string ball = line.substr(0, a), mate = line.substr(a, b - a), opp = line.substr(b);
      cur.ball = {field(ball, "x"), field(ball, "y")};
      cur.ball_vel = {field(ball, "vx"), field(ball, "vy")};
      for (auto [text, p] : {std::pair{mate, &cur.mate}, std::pair{opp, &cur.opponent}}) {
        p->pos = {field(text, "x"), field(text, "y")};
        p->body_committed = field(text, "body");
        p->neck_committed = field(text, "neck");
      }
    } else if (line.rfind("(see ", 0) == 0) {
      cur.see = line;
      out.push_back(cur);
    }
  }
  return out;
}

// Splits "(see T (a) (b) ...)" into the entry texts.
std::vector<std::string> entries(const std::string& see) {
  std::vector<std::string> out;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < see.size(); ++i) {
    if (see[i] == '(') {
      if (++depth == 2) start = i;
    } else if (see[i] == ')') {
      if (depth-- == 2) out.push_back(see.substr(start, i - start + 1));
    }
  }
  return out;
}

// Name part "((p "Beta" 1) " and the numbers after it.
std::pair<std::string, std::vector<std::string>> split(const std::string& entry) {
  const auto close = entry.find(')');
  std::istringstream rest(entry.substr(close + 1, entry.size() - close - 2));
  std::vector<std::string> nums;
  for (std::string t; rest >> t;) nums.push_back(t);
  return {entry.substr(1, close), nums};
}

WorldState worldFor(const Sample& s) {
  WorldState w;
  w.game.team_names = {"Alpha", "Beta"};
  w.game.time = std::stoi(s.see.substr(5));
  w.ball.pos = s.ball;
  w.ball.vel = s.ball_vel;
  auto setUp = [](PlayerState& p, PlayerId id) {
    p.id = id;
    p.connected = p.enabled = true;
    p.synch_see = true;
  };
  PlayerState& me = w.player({Side::Left, 1});
  setUp(me, {Side::Left, 1});
  me.pos = {s.self.at("x"), s.self.at("y")};
  me.vel = {s.self.at("vx"), s.self.at("vy")};
  me.body_committed = s.self.at("body");
  me.neck_committed = s.self.at("neck");
  me.view_width = s.width == "narrow" ? ViewWidth::Narrow : s.width == "wide" ? ViewWidth::Wide : ViewWidth::Normal;
  PlayerState& mate = w.player({Side::Left, 2});
  mate = s.mate;
  setUp(mate, {Side::Left, 2});
  PlayerState& opp = w.player({Side::Right, 1});
  opp = s.opponent;
  setUp(opp, {Side::Right, 1});
  return w;
}

TEST(SeeSamples, FixtureHasAllSamples) { EXPECT_EQ(loadSamples().size(), 35u); }

TEST(SeeSamples, GeneratedSeeMatchesRealServer) {
  const ServerParam sp;
  const std::vector<PlayerType> types(18, PlayerType::fromServerParam(sp));
  const VisualSensor sensor(sp, types);
  std::mt19937_64 rng(1);
  int compared_entries = 0, exact_entries = 0;
  for (const Sample& s : loadSamples()) {
    if (s.moving) continue;  // truth printed with 6 digits: velocities too coarse for exact DISTCHG
    SCOPED_TRACE("sample " + std::to_string(s.number));
    MessageBuffer out;
    sensor.build(worldFor(s), {Side::Left, 1}, rng, out);
    const auto want = entries(s.see), got = entries(std::string(out.view()));
    ASSERT_EQ(got.size(), want.size()) << "expected " << s.see << "\n     got " << out.view();
    EXPECT_EQ(std::string(out.view()).substr(0, 7), s.see.substr(0, 7));
    for (std::size_t i = 0; i < want.size(); ++i) {
      ++compared_entries;
      if (got[i] == want[i]) {
        ++exact_entries;
        continue;
      }
      // Only a random fading difference is allowed: same name modulo unum, same DIST and DIR.
      const auto [wname, wnums] = split(want[i]);
      const auto [gname, gnums] = split(got[i]);
      ASSERT_GE(wnums.size(), 2u);
      ASSERT_GE(gnums.size(), 2u) << got[i];
      const double dist = std::stod(wnums[0]);
      EXPECT_TRUE(dist > 20.0 && dist < 40.0) << "deterministic entry differs: want " << want[i] << " got " << got[i];
      EXPECT_EQ(gnums[0], wnums[0]) << want[i] << " vs " << got[i];
      EXPECT_EQ(gnums[1], wnums[1]) << want[i] << " vs " << got[i];
      EXPECT_EQ(gname.substr(0, 8), wname.substr(0, 8)) << want[i] << " vs " << got[i];
    }
  }
  EXPECT_GT(compared_entries, 700);
  EXPECT_GT(exact_entries, compared_entries * 8 / 10);
}

TEST(SeeSamples, MovingSamplesMatchInNamesDistancesAndDirections) {
  const ServerParam sp;
  const std::vector<PlayerType> types(18, PlayerType::fromServerParam(sp));
  const VisualSensor sensor(sp, types);
  std::mt19937_64 rng(2);
  for (const Sample& s : loadSamples()) {
    if (!s.moving) continue;
    SCOPED_TRACE("sample " + std::to_string(s.number));
    MessageBuffer out;
    sensor.build(worldFor(s), {Side::Left, 1}, rng, out);
    const auto want = entries(s.see), got = entries(std::string(out.view()));
    ASSERT_EQ(got.size(), want.size()) << "expected " << s.see << "\n     got " << out.view();
    for (std::size_t i = 0; i < want.size(); ++i) {
      const auto [wname, wnums] = split(want[i]);
      const auto [gname, gnums] = split(got[i]);
      EXPECT_EQ(gname.substr(0, 8), wname.substr(0, 8));
      ASSERT_GE(gnums.size(), 2u);
      EXPECT_NEAR(std::stod(gnums[0]), std::stod(wnums[0]), 0.1 + 1e-9) << want[i] << " vs " << got[i];
      EXPECT_NEAR(std::stod(gnums[1]), std::stod(wnums[1]), 1.0) << want[i] << " vs " << got[i];
    }
  }
}

}  // namespace
}  // namespace pg::server
