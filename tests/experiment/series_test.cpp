// The game runner and the series, end to end with stand-in server and player programs: scores,
// timeouts, interruption, sides, resuming a killed learning run without losing or doubling anything.
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "experiment/logs/episode_log.h"
#include "experiment/results/results_file.h"
#include "experiment/run/child_process.h"
#include "experiment/run/connection_watch.h"
#include "experiment/run/game_runner.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/report/policy_behaviour.h"
#include "experiment/series/learning_series.h"
#include "experiment/util/files.h"
#include "fake_settings.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

GameSpec fakeGame(const fs::path& dir, std::uint64_t seed) {
  GameSpec spec;
  spec.server = EXPERIMENT_FAKE_SERVER;
  spec.player = EXPERIMENT_FAKE_PLAYER;
  spec.working_dir = dir;
  spec.left.name = "Alpha";
  spec.right.name = "Beta";
  spec.seed = seed;
  spec.out_dir = dir / "game";
  spec.timeout = std::chrono::seconds(20);
  return spec;
}

int weightsCount(const fs::path& dir, int unum) {
  int games = -1;
  std::istringstream(readTextFile(dir / ("midfielder_" + std::to_string(unum) + ".weights"))) >> games;
  return games;
}

TEST(ServerArguments, CarryTheFixedOptionsAndPorts) {
  GameSpec spec;
  spec.server = "/x/soccer_server";
  spec.seed = 42;
  spec.half_time = 10.0;
  spec.out_dir = "/runs/g";
  PortAllocator allocator(30000, 30100);
  const PortLease ports = allocator.acquire();
  const auto args = serverArguments(spec, ports);
  const auto has = [&](const std::string& a) { return std::find(args.begin(), args.end(), a) != args.end(); };
  EXPECT_TRUE(has("server::port=" + std::to_string(ports.playerPort())));
  EXPECT_TRUE(has("server::coach_port=" + std::to_string(ports.playerPort() + 1)));
  EXPECT_TRUE(has("server::olcoach_port=" + std::to_string(ports.playerPort() + 2)));
  for (const char* a : {"server::synch_mode=true", "server::auto_mode=true", "server::nr_extra_halfs=0",
                        "server::penalty_shoot_outs=false", "server::game_log_dir=/runs/g",
                        "server::text_log_dir=/runs/g", "player::random_seed=42", "server::half_time=10", "--seed"})
    EXPECT_TRUE(has(a)) << a;
  spec.server = "/usr/local/bin/rcssserver";  // a real server gets no --seed
  const auto real_args = serverArguments(spec, ports);
  EXPECT_EQ(std::count(real_args.begin(), real_args.end(), "--seed"), 0);
}

TEST(ServerArguments, OurOwnOptionsGoToOurServerOnlyBeforeTheParameters) {
  GameSpec spec;
  spec.server = "/x/soccer_server";
  spec.out_dir = "/runs/g";
  spec.own_server_options = {"--catch-rules", "13"};
  spec.extra_server_args = {"server::drop_ball_time=200"};
  PortAllocator allocator(30000, 30100);
  const PortLease ports = allocator.acquire();
  const auto ours = serverArguments(spec, ports);
  const auto option = std::find(ours.begin(), ours.end(), "--catch-rules");
  ASSERT_NE(option, ours.end());
  ASSERT_NE(option + 1, ours.end());
  EXPECT_EQ(*(option + 1), "13");
  EXPECT_LT(option - ours.begin(), std::find(ours.begin(), ours.end(), "server::drop_ball_time=200") - ours.begin());
  spec.server = "/usr/local/bin/rcssserver";  // would refuse an option it does not know
  const auto real = serverArguments(spec, ports);
  EXPECT_EQ(std::count(real.begin(), real.end(), "--catch-rules"), 0);
  EXPECT_EQ(std::count(real.begin(), real.end(), "13"), 0);
  EXPECT_EQ(std::count(real.begin(), real.end(), "server::drop_ball_time=200"), 1);
}

TEST(PlayerArguments, GoalieFirstAndPolicyOptions) {
  TeamSetup team{"PGLearn", "learn", fs::path("/w"), 10.0, 0.1, std::string("/e/mf_{unum}.csv"), {"--x", "y"},
                 std::string("/d/mf_{unum}.csv")};
  const auto goalie = playerArguments(team, 6000, 0, 5);
  const std::vector<std::string> expected = {"--host", "127.0.0.1", "--port", "6000", "--team", "PGLearn", "--goalie",
                                             "--seed", "5", "--policy", "learn", "--weights", "/w", "--temperature",
                                             "10", "--learning-rate", "0.1", "--episode-log", "/e/mf_{unum}.csv",
                                             "--decision-log", "/d/mf_{unum}.csv", "--x", "y"};
  EXPECT_EQ(goalie, expected);
  const auto field_player = playerArguments(team, 6000, 3, 5);
  EXPECT_EQ(std::count(field_player.begin(), field_player.end(), "--goalie"), 0);
}

TEST(PortAllocator, HandsOutDistinctFreeTriples) {
  PortAllocator allocator(31000, 31030);
  const PortLease a = allocator.acquire();
  const PortLease b = allocator.acquire();
  EXPECT_NE(a.playerPort(), b.playerPort());
  EXPECT_GE(std::abs(a.playerPort() - b.playerPort()), 3);
  EXPECT_TRUE(udpPortFree(a.coachPort()));
}

// Live (not zombie) processes of process group `group`, from /proc. A killed orphan stays a zombie until
// whoever adopted it reaps it, which some sandboxes do late; a zombie holds no port and no file.
int liveProcessesInGroup(pid_t group) {
  int live = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    std::ifstream stat(entry.path() / "stat");
    std::string text;
    if (!std::getline(stat, text)) continue;
    // pid (comm) state ppid pgrp ...; comm may hold spaces, so read after the last ')'.
    std::istringstream rest(text.substr(text.rfind(')') + 1));
    char state = 0;
    long ppid = 0, pgrp = 0;
    if (rest >> state >> ppid >> pgrp && pgrp == group && state != 'Z') ++live;
  }
  return live;
}

TEST(ChildProcess, StopsTheWholeGroupAndReportsMissingPrograms) {
  const TempDir dir;
  ChildProcess sleeper(LaunchSpec{"/bin/sh", {"-c", "sleep 30 & sleep 30"}, dir.path() / "out.log", {}, {}});
  EXPECT_TRUE(sleeper.running());
  EXPECT_GE(liveProcessesInGroup(sleeper.pid()), 1);
  sleeper.stop(std::chrono::milliseconds(200));
  EXPECT_FALSE(sleeper.running());
  // No process of the group is left running. The SIGKILL to the group is sent when stop() returns, but
  // a loaded kernel may take a moment to end the background sleep (it is not our child to wait for).
  const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (liveProcessesInGroup(sleeper.pid()) > 0 && std::chrono::steady_clock::now() < limit)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(liveProcessesInGroup(sleeper.pid()), 0);
  EXPECT_THROW(ChildProcess(LaunchSpec{dir.path() / "missing", {}, dir.path() / "out.log", {}, {}}),
               std::runtime_error);
}

TEST(ChildProcess, WaitForAnyExitWakesWhenAChildEnds) {
  const TempDir dir;
  ChildProcess quick(LaunchSpec{"/bin/sh", {"-c", "sleep 0.2"}, dir.path() / "out.log", {}, {}});
  ChildProcess slow(LaunchSpec{"/bin/sh", {"-c", "sleep 30"}, dir.path() / "out.log", {}, {}});
  const auto start = std::chrono::steady_clock::now();
  while (quick.running() && std::chrono::steady_clock::now() - start < std::chrono::seconds(20))
    waitForAnyExit({&quick, &slow}, std::chrono::seconds(20));
  EXPECT_FALSE(quick.running());
  EXPECT_EQ(quick.exitCode(), 0);
  EXPECT_TRUE(slow.running());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));  // woken, not timed out
  slow.stop(std::chrono::milliseconds(200));
  waitForAnyExit({&quick, &slow}, std::chrono::seconds(20));  // nobody left: returns at once
}

TEST(ConnectionWatch, CountsTheConnectedLinesAsTheyAreAppended) {
  const TempDir dir;
  const fs::path log = dir.path() / "players.log";
  ConnectionWatch watch(log);
  EXPECT_TRUE(fs::exists(log));
  EXPECT_EQ(watch.connected(), 0);
  std::ofstream out(log, std::ios::app);
  out << "player: seed 5\nplayer: connected as L 1\nplayer: conn" << std::flush;
  EXPECT_EQ(watch.connected(), 1);
  out << "ected as L 2\nplayer: connected as L 3\n" << std::flush;  // a line split over two reads
  EXPECT_EQ(watch.connected(), 3);
  EXPECT_EQ(watch.connected(), 3);
  // A player that connects later wakes the wait; one that exits without connecting ends it.
  ChildProcess late(LaunchSpec{"/bin/sh", {"-c", "sleep 0.2; echo 'player: connected as L 4'"}, log, {}, {}});
  EXPECT_TRUE(watch.waitFor(4, late, std::chrono::seconds(20)));
  ChildProcess failing(LaunchSpec{"/bin/sh", {"-c", "echo 'player: no init reply'; exit 1"}, log, {}, {}});
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(watch.waitFor(5, failing, std::chrono::seconds(20)));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));
  EXPECT_EQ(watch.connected(), 4);
}

TEST(PlayGame, StartsEachPlayerOnceTheOneBeforeHasConnected) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  playGame(fakeGame(dir.path(), 7), ports, [] { return false; });
  // The stand-in prints its side and number from the server's reply: in start order, goalie first.
  for (const auto& [team, side] : {std::pair{"left_players.log", "l"}, std::pair{"right_players.log", "r"}}) {
    std::string expected;
    for (int unum = 1; unum <= 11; ++unum)
      expected += std::string("player: connected as ") + side + " " + std::to_string(unum) + "\n";
    EXPECT_EQ(readTextFile(dir.path() / "game" / team), expected) << team;
  }
}

TEST(PlayGame, APlayerThatNeverConnectsHoldsUpNobodyButTheGameDoesNotCount) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  GameSpec spec = fakeGame(dir.path(), 7);
  spec.left.extra_args = spec.right.extra_args = {"--fake-silent-unum", "3"};
  spec.pacing.connect_limit = std::chrono::seconds(30);  // were it waited for, the game would time out (20 s)
  try {
    playGame(spec, ports, [] { return false; });
    FAIL() << "a game with a player missing was counted";
  } catch (const GameError& e) {
    EXPECT_NE(std::string(e.what()).find("only 10 of 11 Alpha players connected"), std::string::npos) << e.what();
  }
  const std::string left = readTextFile(dir.path() / "game" / "left_players.log");
  EXPECT_EQ(std::count(left.begin(), left.end(), '\n'), 10) << left;
  EXPECT_EQ(left.find("connected as l 3\n"), std::string::npos);
  EXPECT_NE(left.find("connected as l 11\n"), std::string::npos);
}

TEST(PlayGame, ReadsTheScoreFromTheGameLog) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  const GameOutcome outcome = playGame(fakeGame(dir.path(), 7), ports, [] { return false; });
  EXPECT_EQ(outcome.score_source, "rcg");
  EXPECT_EQ(outcome.score.left_team, "Alpha");
  EXPECT_EQ(outcome.score.right_team, "Beta");
  EXPECT_EQ(outcome.score.left_score, 7 % 3);
  EXPECT_EQ(outcome.score.right_score, (7 / 3) % 3);
  EXPECT_EQ(outcome.score.cycle, 6000);
  EXPECT_EQ(outcome.players_killed, 0);
  ASSERT_TRUE(outcome.rcg);
  EXPECT_NE(readTextFile(dir.path() / "game" / "server.log").find("22 players"), std::string::npos);
}

// The players are SCHED_BATCH (GameSpec::batch_scheduled_players); the server keeps our policy.
TEST(PlayGame, ThePlayersAreBatchScheduledAndTheServerIsNot) {
  const std::string ours = "policy=" + std::to_string(::sched_getscheduler(0)) + "\n";
  const std::string batch = "policy=" + std::to_string(SCHED_BATCH) + "\n";
  ASSERT_NE(ours, batch) << "run the test with the default policy";
  for (const bool batch_players : {true, false}) {
    const TempDir dir;
    PortAllocator ports(defaultFirstPort(), 60000);
    GameSpec spec = fakeGame(dir.path(), 7);
    spec.batch_scheduled_players = batch_players;
    spec.left.extra_args = spec.right.extra_args = {"--log-dir", spec.out_dir.string()};
    playGame(spec, ports, [] { return false; });
    const fs::path notes = spec.out_dir / "scheduling";
    EXPECT_EQ(readTextFile(notes / "server.txt"), ours);
    int players = 0;
    for (const auto& entry : fs::directory_iterator(notes)) {
      if (entry.path().filename() == "server.txt") continue;
      ++players;
      EXPECT_EQ(readTextFile(entry.path()), batch_players ? batch : ours) << entry.path();
    }
    EXPECT_EQ(players, 22);
  }
}

TEST(PlayGame, TimeoutStopsEverything) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  GameSpec spec = fakeGame(dir.path(), 1);
  spec.extra_server_args = {"fake::hang=true"};
  spec.timeout = std::chrono::seconds(2);
  EXPECT_THROW(playGame(spec, ports, [] { return false; }), GameError);
  // The server held the port; after the clean stop it is free again.
  const std::string log = readTextFile(dir.path() / "game" / "server.log");
  EXPECT_NE(log.find("22 players"), std::string::npos) << log;
}

TEST(PlayGame, AGameCutShortDoesNotCount) {
  // A server stopped by a signal (scancel signals every process of a job) writes its final score at
  // whatever cycle it was: short of the 6000 cycles of two 300 s halves, that is no result.
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  GameSpec spec = fakeGame(dir.path(), 1);
  spec.extra_server_args = {"fake::end_cycle=149"};
  try {
    playGame(spec, ports, [] { return false; });
    ADD_FAILURE() << "a game that ended at cycle 149 counted";
  } catch (const GameError& e) {
    EXPECT_NE(std::string(e.what()).find("ended at cycle 149 of 6000"), std::string::npos) << e.what();
  }
  spec.extra_server_args = {"fake::end_cycle=200"};
  spec.half_time = 10.0;  // 200 cycles: a full game
  EXPECT_EQ(playGame(spec, ports, [] { return false; }).score.cycle, 200);
  // Server options that change the length leave it unknown: no check.
  spec.extra_server_args = {"fake::end_cycle=149", "server::nr_normal_halfs=1"};
  EXPECT_EQ(playGame(spec, ports, [] { return false; }).score.cycle, 149);
}

TEST(PlayGame, StopRequestInterrupts) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  GameSpec spec = fakeGame(dir.path(), 1);
  spec.extra_server_args = {"fake::hang=true"};
  const auto start = std::chrono::steady_clock::now();
  const auto stop = [start] { return std::chrono::steady_clock::now() - start > std::chrono::seconds(2); };
  EXPECT_THROW(playGame(spec, ports, stop), GameInterrupted);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(LearningSeries, ResumesAfterAFailedGameWithoutLosingOrDoubling) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  LearningConfig config;
  config.out = dir.path() / "run";
  config.games = 3;
  config.seed = 0;
  config.checkpoints = {1, 3};
  config.game = fakeSettings(dir.path());
  config.game.attempts = 1;
  // Game 2 (seed 2) breaks off: the run stops there, as if killed, after its players saved once.
  config.game.server_args = {"fake::crash_seed=2"};
  std::ostringstream log;
  EXPECT_THROW(runLearning(config, ports, log), GameError);
  const LearningLayout layout(config.out);
  EXPECT_EQ(loadResults(layout.results(), learningCsvHeader()).records.size(), 1u);
  EXPECT_EQ(weightsCount(layout.weights(), 8), 2);  // the half-played game 2 left its mark...
  EXPECT_EQ(weightsCount(layout.checkpoint(1), 8), 1);

  config.game.server_args.clear();
  const auto records = runLearning(config, ports, log);
  ASSERT_EQ(records.size(), 3u);
  for (int unum = 6; unum <= 9; ++unum) {
    EXPECT_EQ(weightsCount(layout.weights(), unum), 3) << unum;  // ...which the resume took back
    EXPECT_EQ(readEpisodeLog(layout.episodes() / ("mf_" + std::to_string(unum) + ".csv")).size(), 3u);
  }
  EXPECT_EQ(weightsCount(layout.checkpoint(1), 8), 1);
  EXPECT_EQ(weightsCount(layout.checkpoint(3), 8), 3);
  EXPECT_EQ(records[0].subject_side, Side::Left);
  EXPECT_EQ(records[0].left_team, "PGLearn");
  EXPECT_EQ(records[1].right_team, "PGLearn");
  EXPECT_EQ(records[1].seed, 2u);
  EXPECT_NE(log.str().find("put back"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("game 3 of 3: PGLearn "), std::string::npos) << log.str();
  // The text logs of series games are not kept, the game logs are (gzipped when gzip is installed).
  const fs::path game3 = gameFolder(config.out, "learn", 3);
  EXPECT_FALSE(fs::exists(game3 / "fake.rcl"));
  const bool gzipped = fs::exists(game3 / "PGLearn_0-vs-PGRandom_1.rcg.gz");
  EXPECT_TRUE(gzipped || fs::exists(game3 / "PGLearn_0-vs-PGRandom_1.rcg"));
  if (!findInPath("gzip").empty()) {
    EXPECT_TRUE(gzipped);
  }

  // Nothing is left to play.
  std::ostringstream again;
  EXPECT_EQ(runLearning(config, ports, again).size(), 3u);
  EXPECT_EQ(again.str().find("game "), std::string::npos) << again.str();
  // Resuming with another seed would mix two experiments: refused.
  config.seed = 9;
  EXPECT_THROW(runLearning(config, ports, again), std::runtime_error);
}

TEST(EvaluationSeries, ParallelGamesAlternateSidesAndResume) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  fs::create_directories(dir.path() / "weights");
  std::ofstream(dir.path() / "weights" / "midfielder_8.weights") << "5\n";
  EvaluationConfig config;
  config.out = dir.path() / "eval";
  config.weights = dir.path() / "weights";
  config.games = 4;
  config.jobs = 2;
  config.seed = 0;
  config.game = fakeSettings(dir.path());
  std::ostringstream log;
  const auto records = runEvaluation(config, ports, log);
  ASSERT_EQ(records.size(), 4u);
  for (const GameRecord& r : records) {
    EXPECT_EQ(r.subject_side, r.game % 2 == 1 ? Side::Left : Side::Right);
    EXPECT_EQ(r.subject_side == Side::Left ? r.left_team : r.right_team, "PGEval");
    EXPECT_EQ(r.seed, 100000u + static_cast<unsigned>(r.game));
    EXPECT_EQ(r.left_score, static_cast<int>(r.seed % 3));
  }
  // The evaluated weights were copied, and the greedy team did not change them.
  EXPECT_EQ(weightsCount(config.out / "weights", 8), 5);
  // Each game's evaluated midfielders (and only theirs) wrote their decisions into that game's folder.
  const PolicyBehaviour chosen = summarizeDecisions(config.out);
  EXPECT_EQ(chosen.games, 4);
  EXPECT_EQ(chosen.decisions, 4 * 4);  // the fake player writes one row per midfielder
  EXPECT_EQ(chosen.dribbles, 4);       // number 6 dribbles, 7..9 pass
  EXPECT_EQ(chosen.goalkeeper_passes, 4);
  std::ostringstream again;
  EXPECT_EQ(runEvaluation(config, ports, again).size(), 4u);
  EXPECT_EQ(again.str().find("game "), std::string::npos);
}

TEST(EvaluationSeries, RefusesWeightsFolderWithoutWeights) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  EvaluationConfig config;
  config.out = dir.path() / "eval";
  config.weights = dir.path() / "empty";
  config.game = fakeSettings(dir.path());
  std::ostringstream log;
  EXPECT_THROW(runEvaluation(config, ports, log), std::runtime_error);  // missing folder
  fs::create_directories(*config.weights);
  try {
    runEvaluation(config, ports, log);
    ADD_FAILURE() << "an empty weights folder must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no .weights file"), std::string::npos) << e.what();
  }
}

TEST(EvaluationSeries, AFailedGameIsPlayedAgain) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  EvaluationConfig config;
  config.out = dir.path() / "eval";
  config.games = 2;
  config.game = fakeSettings(dir.path());
  config.game.server_args = {"fake::crash_once=" + (dir.path() / "crashed").string()};
  std::ostringstream log;
  const auto records = runEvaluation(config, ports, log);
  EXPECT_EQ(records.size(), 2u);
  EXPECT_TRUE(fs::exists(dir.path() / "crashed"));
  EXPECT_NE(log.str().find("evaluate: game 1 failed (no final score"), std::string::npos) << log.str();
  // With no attempt to spare, the failed game is given up, the others are played, and the series
  // ends with an error naming it.
  config.out = dir.path() / "eval2";
  config.game.attempts = 1;
  fs::remove(dir.path() / "crashed");
  try {
    runEvaluation(config, ports, log);
    ADD_FAILURE() << "a given-up game must end the series with an error";
  } catch (const GameError& e) {
    EXPECT_NE(std::string(e.what()).find("evaluation games 1 failed"), std::string::npos) << e.what();
  }
  const auto played = loadResults(evaluationResults(config.out), evaluationCsvHeader()).records;
  ASSERT_EQ(played.size(), 1u);
  EXPECT_EQ(played[0].game, 2);
}

}  // namespace
}  // namespace pg::experiment
