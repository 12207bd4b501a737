// The offline possession episodes of a game log (bench/reference/reference_figures.h) against the
// same episodes computed live. A short seeded game of our team (profile uva2003) on our server;
// a trainer with its eye on feeds reference::TruthPossession cycle by cycle from its see_global (the
// true positions) and the referee's messages, while the server writes the .rcg; afterwards the
// .rcg's episodes must be the live ones, episode for episode.
//
// Why the live side is a trainer and not a learning midfielder: the midfielder's tracker sees the
// world through its own noisy, partial view, so its episodes are its belief and differ from the
// truth by design. The trainer sees the truth, as the game log does; both sides run the same
// learning::PossessionTracker through the same adapter. The midfielders' own episode logs are
// compared too, and how many of their episodes agree is printed (not asserted).
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "../integration/live_support.h"
#include "common/protocol/play_mode.h"
#include "reference_figures.h"
#include "server/log/rcg_reader.h"
#include "truth_possession.h"

namespace pg::live {
namespace {

using namespace std::chrono_literals;

// "goal_l_2" (the referee adds the score) -> goal_l; other messages that are no mode -> nullopt.
std::optional<PlayMode> modeOfMessage(const std::string& message) {
  if (message.rfind("goal_l_", 0) == 0) return PlayMode::GoalLeft;
  if (message.rfind("goal_r_", 0) == 0) return PlayMode::GoalRight;
  return parsePlayMode(message);
}

std::unique_ptr<ChildProcess> startTeam(const ServerProcess& server, const std::filesystem::path& dir,
                                        const std::string& team, int seed) {
  const std::string root = PASSGRAD_SOURCE_DIR;
  std::vector<std::string> argv = {"/bin/bash", root + "/scripts/start_team.sh", "-h", "127.0.0.1", "-p",
                                   std::to_string(server.playerPort()), "-t", team, "--profile", "uva2003",
                                   "--seed", std::to_string(seed), "--weights", (dir / ("weights-" + team)).string(),
                                   "--episode-log", (dir / (team + "-episodes-{unum}.csv")).string()};
  return std::make_unique<ChildProcess>(argv, dir / (team + ".err"), dir / (team + ".out"), std::nullopt,
                                        Environment{{"PLAYER_BIN", binary("player")},
                                                    {"LOG_ROOT", (dir / "logs").string()}});
}

bool teamConnected(const std::filesystem::path& logs, const std::string& team) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(logs, ec)) {
    if (e.path().filename().string().rfind("team-" + team + "-", 0) != 0) continue;
    std::ifstream log(e.path() / "player-11.log");
    std::string line;
    while (std::getline(log, line))
      if (line.find("connected as") != std::string::npos) return true;
  }
  return false;
}

struct Key {
  Side side;
  int begin, end;
  learning::EpisodeEnd reason;
  bool operator==(const Key&) const = default;
};

std::string describe(const Key& k) {
  return std::string(k.side == Side::Left ? "l" : "r") + " " + std::to_string(k.begin) + ".." +
         std::to_string(k.end) + " end " + std::to_string(static_cast<int>(k.reason));
}

TEST(ReferenceLive, OfflineEpisodesOfTheRcgAreTheLiveTrackersEpisodes) {
  if (externalServer()) GTEST_SKIP() << "plays on our server only";
  TempDir dir;
  ServerProcess server(dir.path(), true,
                       {"server::auto_mode=true", "server::half_time=30", "server::nr_extra_halfs=0",
                        "server::penalty_shoot_outs=false", "server::game_log_compression=0"});
  Trainer trainer(server.trainerPort());
  const auto left = startTeam(server, dir.path(), "Left", 5);
  for (int i = 0; i < 1000 && !teamConnected(dir.path() / "logs", "Left"); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(teamConnected(dir.path() / "logs", "Left"));
  const auto right = startTeam(server, dir.path(), "Right", 6);

  reference::TruthPossession live;
  std::size_t done = 0, heard = 0;
  PlayMode mode = PlayMode::BeforeKickOff;
  int last_time = 0;
  const bool ran = trainer.run(
      [&](const std::vector<TruthFrame>& frames, bool& stop) {
        for (; done < frames.size(); ++done) {
          // The referee's messages that came before this frame set its mode.
          while (heard < trainer.referee().size() && trainer.refereeFrames()[heard] <= done) {
            if (auto m = modeOfMessage(trainer.referee()[heard].second)) mode = *m;
            ++heard;
          }
          const TruthFrame& f = frames[done];
          reference::TruthSnapshot s;
          s.cycle = f.time;
          s.mode = mode;
          s.ball = f.ball_pos;
          for (const TruthPlayer& p : f.players) (p.team == "Left" ? s.left : s.right).push_back(p.pos);
          live.observe(s);
          last_time = f.time;
          if (mode == PlayMode::TimeOver) stop = true;
        }
        return std::vector<std::string>{};
      },
      20000, 50s);
  ASSERT_TRUE(ran) << "the game did not reach time over";
  live.finish(last_time);
  std::this_thread::sleep_for(300ms);  // the server writes the last records and leaves
  server.stop();
  const auto rcg = server.logFile(".rcg");
  ASSERT_TRUE(rcg);
  std::string error;
  const auto log = server::readRcg(rcg->string(), &error);
  ASSERT_TRUE(log) << error;
  const auto offline = reference::episodesOf(*log);

  std::vector<Key> a, b;
  for (const auto& e : live.episodes()) a.push_back({e.side, e.episode.begin, e.episode.end, e.episode.reason});
  for (const auto& e : offline) b.push_back({e.side, e.episode.begin, e.episode.end, e.episode.reason});
  std::cout << "[reference] " << a.size() << " live episodes, " << b.size() << " from the .rcg (game to "
            << last_time << ")" << std::endl;
  ASSERT_GT(a.size(), 10u);
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(describe(a[i]), describe(b[i])) << "episode " << i;
  EXPECT_EQ(a.size(), b.size());

  // The midfielders' own (noisy) view: how many of their episodes are episodes of the truth.
  std::map<std::pair<int, int>, bool> truth_left;
  for (const Key& k : b)
    if (k.side == Side::Left) truth_left[{k.begin, k.end}] = true;
  for (int unum = 6; unum <= 9; ++unum) {
    std::ifstream csv(dir.path() / ("Left-episodes-" + std::to_string(unum) + ".csv"));
    std::string line;
    int rows = 0, same = 0;
    std::getline(csv, line);
    while (std::getline(csv, line)) {
      int episode = 0, begin = 0, end = 0;
      if (std::sscanf(line.c_str(), "%d,%d,%d", &episode, &begin, &end) != 3) continue;
      ++rows;
      same += truth_left.count({begin, end}) ? 1 : 0;
    }
    if (rows > 0)
      std::cout << "[reference] Left " << unum << "'s own tracker: " << rows << " episodes, " << same
                << " of them exactly as in the truth" << std::endl;
  }
}

}  // namespace
}  // namespace pg::live
