// The learner behind its agent-facing interface: choices, episodes, updates, files, modes.
#include "learning/pass_learning_agent.h"

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <numeric>
#include <sstream>
#include <vector>

#include "temp_dir.h"

namespace pg::learning {
namespace {

using testing::TempDir;

WorldView sampleView(int cycle) {
  WorldView v;
  v.current_cycle = cycle;
  v.self_unum = 8;
  v.self_position = {0, 0};
  v.teammates = {{6, Vec2{-15, 10}, cycle - 3}, {9, Vec2{20, -5}, cycle - 40}, {11, Vec2{35, 5}, cycle}};
  v.opponents = {{std::nullopt, Vec2{10, -3}, cycle}, {4, Vec2{30, 8}, cycle - 2}, {5, Vec2{-5, 20}, cycle - 10}};
  return v;
}

// The heuristics of the view's actions in the agent's order (teammates, then self).
std::vector<HeuristicValues> actionsOf(const WorldView& v) {
  std::vector<Vec2> opp;
  for (const auto& o : v.opponents) opp.push_back(o.position);
  std::vector<HeuristicValues> a;
  for (const auto& t : v.teammates)
    a.push_back(evaluateHeuristics(v.self_position, {false, t.position, t.last_seen_cycle}, opp, v.current_cycle));
  a.push_back(evaluateHeuristics(v.self_position, {true, v.self_position, v.current_cycle}, opp, v.current_cycle));
  return a;
}

std::size_t actionIndex(const ActionChoice& c, const WorldView& v) {
  return c.dribble ? v.teammates.size() : *c.teammate_index;
}

LearningOptions optionsIn(const TempDir& dir, PolicyMode mode) {
  LearningOptions o;
  o.policy = mode;
  o.weights_dir = dir.path() / "weights";
  o.episode_log = (dir.path() / "log_{unum}.csv").string();
  return o;
}

std::optional<EpisodeReport> feed(PassLearningAgent& agent, int from, int to, NearestToBall nearest) {
  std::optional<EpisodeReport> last;
  for (int c = from; c <= to; ++c)
    if (auto r = agent.observeCycle({c, nearest, PlayMode::PlayOn, Side::Left, std::nullopt})) last = r;
  return last;
}

std::size_t countLines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

TEST(PassLearningAgent, RandomModeIsUniformAndNeverWritesWeights) {
  TempDir dir;
  PassLearningAgent agent(optionsIn(dir, PolicyMode::Random), 8);
  std::mt19937_64 rng(1);
  const WorldView v = sampleView(100);
  int dribbles = 0, to11 = 0;
  for (int i = 0; i < 400; ++i) {
    const ActionChoice c = agent.choosePass(v, rng);
    EXPECT_DOUBLE_EQ(c.probability, 0.25);
    dribbles += c.dribble;
    to11 += c.receiver_unum == 11;
  }
  EXPECT_GT(dribbles, 60);
  EXPECT_GT(to11, 60);
  feed(agent, 1, 20, NearestToBall::Us);
  agent.choosePass(sampleView(21), rng);
  const auto report = feed(agent, 21, 40, NearestToBall::Them);
  ASSERT_TRUE(report);
  EXPECT_FALSE(report->learned);
  agent.endGame(50);
  EXPECT_EQ(agent.weights(), Weights{});
  EXPECT_FALSE(std::filesystem::exists(weightsPath(dir.path() / "weights", 8)));
}

TEST(PassLearningAgent, DribbleAndPassChoicesNameTheReceiver) {
  TempDir dir;
  PassLearningAgent agent(optionsIn(dir, PolicyMode::Random), 8);
  std::mt19937_64 rng(4);
  const WorldView v = sampleView(10);
  for (int i = 0; i < 50; ++i) {
    const auto c = agent.choosePass(v, rng);
    if (c.dribble) {
      EXPECT_EQ(c.receiver_unum, 8);
      EXPECT_EQ(c.target, v.self_position);
      EXPECT_FALSE(c.teammate_index);
    } else {
      ASSERT_TRUE(c.teammate_index);
      EXPECT_EQ(c.receiver_unum, v.teammates[*c.teammate_index].unum);
      EXPECT_EQ(c.target, v.teammates[*c.teammate_index].position);
    }
  }
}

TEST(PassLearningAgent, LearnModeAppliesTheUpdateAndSavesAtGameEnd) {
  TempDir dir;
  const LearningOptions options = optionsIn(dir, PolicyMode::Learn);
  Weights expected{};
  {
    PassLearningAgent agent(options, 8);
    std::mt19937_64 rng(7);
    feed(agent, 1, 7, NearestToBall::Us);  // our episode from cycle 1
    ASSERT_EQ(agent.tracker().episodeBegin(), 1);
    const WorldView v = sampleView(8);
    const ActionChoice c = agent.choosePass(v, rng);
    // Independent expectation: w = 0, so pi is uniform and e_j = (U_j(a) - mean_j) / T.
    const auto actions = actionsOf(v);
    for (std::size_t j = 0; j < kHeuristicCount; ++j) {
      double mean = 0;
      for (const auto& u : actions) mean += u[j] / static_cast<double>(actions.size());
      expected[j] = 0.1 * (-1.0 / 30.0) * (actions[actionIndex(c, v)][j] - mean) / 10.0;
    }
    feed(agent, 8, 30, NearestToBall::Us);
    const auto report = feed(agent, 31, 36, NearestToBall::Them);  // they keep from 31: L = 30
    ASSERT_TRUE(report);
    EXPECT_TRUE(report->learned);
    EXPECT_EQ(report->episode.length(), 30);
    EXPECT_EQ(report->decisions, 1u);
    EXPECT_DOUBLE_EQ(report->reward, -1.0 / 30.0);
    for (std::size_t j = 0; j < kHeuristicCount; ++j) EXPECT_NEAR(agent.weights()[j], expected[j], 1e-15) << j;
    EXPECT_FALSE(std::filesystem::exists(weightsPath(options.weights_dir, 8)));  // N = 50 not reached
    agent.endGame(100);
    agent.endGame(101);  // harmless
  }
  const auto saved = loadWeights(weightsPath(options.weights_dir, 8), 8);
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->games_learned, 1);
  EXPECT_EQ(saved->episodes_learned, 1);
  for (std::size_t j = 0; j < kHeuristicCount; ++j) EXPECT_NEAR(saved->weights[j], expected[j], 1e-15);
  EXPECT_EQ(countLines(dir / "log_8.csv"), 2u);

  // The next game resumes from the file and appends to the log.
  PassLearningAgent next(options, 8);
  EXPECT_EQ(next.weights(), saved->weights);
  EXPECT_EQ(next.record().games_learned, 1);
  std::mt19937_64 rng(9);
  feed(next, 1, 10, NearestToBall::Us);
  next.choosePass(sampleView(11), rng);
  feed(next, 11, 20, NearestToBall::Us);
  const auto closed = next.endGame(25);  // the open episode is learned from at the end
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->episode.reason, EpisodeEnd::GameEnd);
  EXPECT_TRUE(closed->learned);
  const auto again = loadWeights(weightsPath(options.weights_dir, 8), 8);
  EXPECT_EQ(again->games_learned, 2);
  EXPECT_EQ(again->episodes_learned, 2);
  std::ifstream log(dir / "log_8.csv");
  std::string header, first, second;
  std::getline(log, header);
  std::getline(log, first);
  std::getline(log, second);
  EXPECT_EQ(EpisodeLog::parseRow(second).episode, 2);
  EXPECT_EQ(EpisodeLog::parseRow(second).weights, again->weights);
}

// running_mean through the agent: b is the mean of the earlier learned episodes' rewards, the window
// is saved at game end and the next game's first update uses it; a greedy agent never changes it.
TEST(PassLearningAgent, TheRunningMeanBaselineCarriesOverToTheNextGame) {
  TempDir dir;
  LearningOptions options = optionsIn(dir, PolicyMode::Learn);
  options.reward_baseline = RewardBaseline::RunningMean;
  options.episode_log = "none";
  std::mt19937_64 rng(21);
  // One episode of ours from `c`: a decision at c + 9, the opponent keeps the ball from c + kept.
  auto episode = [&](PassLearningAgent& agent, int c, int kept) {
    feed(agent, c, c + 8, NearestToBall::Us);
    agent.choosePass(sampleView(c + 9), rng);
    feed(agent, c + 9, c + kept - 1, NearestToBall::Us);
    return feed(agent, c + kept, c + kept + 9, NearestToBall::Them);
  };
  std::vector<double> rewards;
  {
    PassLearningAgent agent(options, 8);
    int c = 1;
    for (const int kept : {20, 40, 25}) {
      const auto report = episode(agent, c, kept);
      ASSERT_TRUE(report && report->learned);
      EXPECT_DOUBLE_EQ(report->reward, -1.0 / kept);
      const double b = rewards.empty() ? 0.0
                                       : std::accumulate(rewards.begin(), rewards.end(), 0.0) /
                                             static_cast<double>(rewards.size());
      EXPECT_DOUBLE_EQ(report->baseline, b);
      rewards.push_back(report->reward);
      c += kept + 20;
    }
    agent.endGame(1000);
  }
  const auto saved = loadWeights(weightsPath(options.weights_dir, 8), 8);
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->recent_rewards, rewards);

  PassLearningAgent next(options, 8);
  const auto report = episode(next, 1, 30);
  ASSERT_TRUE(report && report->learned);
  EXPECT_DOUBLE_EQ(report->baseline, (rewards[0] + rewards[1] + rewards[2]) / 3.0);
  next.endGame(500);
  rewards.push_back(-1.0 / 30);
  EXPECT_EQ(loadWeights(weightsPath(options.weights_dir, 8), 8)->recent_rewards, rewards);

  options.policy = PolicyMode::Greedy;
  PassLearningAgent greedy(options, 8);
  const auto played = episode(greedy, 1, 30);
  ASSERT_TRUE(played);
  EXPECT_FALSE(played->learned);
  EXPECT_EQ(played->baseline, 0.0);
  greedy.endGame(500);
  EXPECT_EQ(loadWeights(weightsPath(options.weights_dir, 8), 8)->recent_rewards, rewards);
}

TEST(PassLearningAgent, DecisionsInARunThatNeverKeptTheBallAreNotRewarded) {
  TempDir dir;
  PassLearningAgent agent(optionsIn(dir, PolicyMode::Learn), 8);
  std::mt19937_64 rng(3);
  feed(agent, 1, 20, NearestToBall::Them);
  feed(agent, 21, 23, NearestToBall::Us);  // three cycles of ours
  agent.choosePass(sampleView(22), rng);
  feed(agent, 24, 40, NearestToBall::Them);
  feed(agent, 41, 60, NearestToBall::Us);  // our episode 41..61, no decision in it
  const auto report = feed(agent, 61, 70, NearestToBall::Them);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->decisions, 0u);
  EXPECT_FALSE(report->learned);
  EXPECT_EQ(agent.weights(), Weights{});
}

TEST(PassLearningAgent, SavesEveryNLearnedEpisodes) {
  TempDir dir;
  LearningOptions options = optionsIn(dir, PolicyMode::Learn);
  options.save_every_episodes = 2;
  options.episode_log = "none";
  PassLearningAgent agent(options, 7);
  std::mt19937_64 rng(5);
  const auto path = weightsPath(options.weights_dir, 7);
  int c = 1;
  for (int episode = 1; episode <= 2; ++episode) {
    feed(agent, c, c + 9, NearestToBall::Us);
    WorldView v = sampleView(c + 9);
    v.self_unum = 7;
    agent.choosePass(v, rng);
    feed(agent, c + 10, c + 20, NearestToBall::Them);
    c += 40;
    EXPECT_EQ(std::filesystem::exists(path), episode == 2) << episode;
  }
  EXPECT_EQ(loadWeights(path, 7)->episodes_learned, 2);
  EXPECT_EQ(loadWeights(path, 7)->games_learned, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "log_7.csv"));
}

TEST(PassLearningAgent, GreedyUsesLoadedWeightsAndNeverChangesThem) {
  TempDir dir;
  const LearningOptions options = optionsIn(dir, PolicyMode::Greedy);
  EXPECT_THROW(PassLearningAgent(options, 8), WeightsFileError);  // nothing learned to evaluate
  const WeightsRecord learned{8, {0, 0, 0, 10, 0}, 50, 900, {}};  // U4: nearest to the goal wins
  saveWeights(weightsPath(options.weights_dir, 8), learned);
  PassLearningAgent agent(options, 8);
  EXPECT_EQ(agent.temperature(), 0.01);
  std::mt19937_64 rng(2);
  feed(agent, 1, 10, NearestToBall::Us);
  for (int i = 0; i < 100; ++i) {
    const auto choice = agent.choosePass(sampleView(11), rng);
    EXPECT_EQ(choice.receiver_unum, 11);  // (35, 5) is the teammate nearest the opponent goal
    EXPECT_NEAR(choice.probability, 1.0, 1e-12);
  }
  const auto report = feed(agent, 11, 30, NearestToBall::Them);
  ASSERT_TRUE(report);
  EXPECT_FALSE(report->learned);
  agent.endGame(40);
  EXPECT_EQ(agent.weights(), learned.weights);
  EXPECT_EQ(loadWeights(weightsPath(options.weights_dir, 8), 8), learned);  // file untouched
}

// End to end through the agent's interface: our team has kept the ball for 10 cycles when the
// midfielder decides; a pass to the open teammate (number 10) keeps it 60 cycles more, any other
// choice loses it after 2; the opponent then keeps it for 10 cycles. The episodes come from the
// scripted nearest-player observations alone.
TEST(PassLearningAgent, LearnsToPreferThePassThatKeepsTheBallLonger) {
  TempDir dir;
  LearningOptions options = optionsIn(dir, PolicyMode::Learn);
  options.save_every_episodes = 0;
  options.episode_log = "none";
  PassLearningAgent agent(options, 8);
  std::mt19937_64 rng(12);
  auto viewAt = [](int cycle) {
    WorldView v;
    v.current_cycle = cycle;
    v.self_unum = 8;
    v.self_position = {0, 0};
    v.teammates = {{10, Vec2{25, -15}, cycle}, {7, Vec2{-10, 20}, cycle - 60}};
    v.opponents = {{std::nullopt, Vec2{-8, 18}, cycle}, {std::nullopt, Vec2{-12, 22}, cycle},
                   {std::nullopt, Vec2{2, 2}, cycle}, {std::nullopt, Vec2{-3, 1}, cycle}};
    return v;
  };
  auto probabilityOfOpenPass = [&](int cycle) {
    const WorldView v = viewAt(cycle);
    return boltzmannProbabilities(actionsOf(v), agent.weights(), agent.temperature())[0];
  };
  EXPECT_NEAR(probabilityOfOpenPass(0), 1.0 / 3.0, 1e-12);
  int c = 1;
  std::size_t learned = 0;
  for (int episode = 0; episode < 8000; ++episode) {
    feed(agent, c, c + 10, NearestToBall::Us);
    const ActionChoice choice = agent.choosePass(viewAt(c + 10), rng);
    const int kept = 10 + (choice.receiver_unum == 10 ? 60 : 2);
    feed(agent, c + 11, c + kept, NearestToBall::Us);
    if (const auto r = feed(agent, c + kept + 1, c + kept + 10, NearestToBall::Them); r && r->learned) ++learned;
    c += kept + 11;
  }
  EXPECT_EQ(learned, 8000u);
  EXPECT_GT(probabilityOfOpenPass(c), 0.9);
}

TEST(PassLearningAgent, TheDecisionLogHasOneRowPerChoiceWithTheChosenHeuristics) {
  TempDir dir;
  LearningOptions options = optionsIn(dir, PolicyMode::Random);
  options.decision_log = (dir.path() / "decisions_{unum}.csv").string();
  const auto path = dir.path() / "decisions_8.csv";
  std::vector<ActionChoice> choices;
  const WorldView v = sampleView(200);
  {
    PassLearningAgent agent(options, 8);
    std::mt19937_64 rng(3);
    for (int i = 0; i < 6; ++i) choices.push_back(agent.choosePass(v, rng));
  }
  {
    PassLearningAgent reopened(options, 8);  // appends after the existing rows, no second header
    std::mt19937_64 rng(4);
    choices.push_back(reopened.choosePass(v, rng));
  }
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, DecisionLog::kHeader);
  const auto actions = actionsOf(v);
  for (const ActionChoice& c : choices) {
    ASSERT_TRUE(std::getline(in, line));
    const HeuristicValues& u = actions[actionIndex(c, v)];
    const DecisionLogRow expected{200, 4, c.dribble, c.receiver_unum, v.self_position, c.target, 0.25, u};
    EXPECT_EQ(line, DecisionLog::formatRow(expected));
    EXPECT_EQ(line.rfind(c.dribble ? "200,4,dribble,8," : "200,4,pass,", 0), 0u) << line;
  }
  EXPECT_FALSE(std::getline(in, line));
  std::ofstream(dir.path() / "other_8.csv") << "cycle,something else\n";
  options.decision_log = (dir.path() / "other_{unum}.csv").string();
  EXPECT_THROW(PassLearningAgent(options, 8), std::runtime_error);
}

// The viewer's panel needs every option of a decision, and the time line the game's episodes: both
// are written beside the decision log (options/, episodes/), in the policy's order, pi summing to 1.
TEST(PassLearningAgent, BesideTheDecisionLogAreEveryOptionWithPiAndTheGamesEpisodes) {
  TempDir dir;
  LearningOptions options = optionsIn(dir, PolicyMode::Learn);
  options.decision_log = (dir.path() / "decisions" / "mf_{unum}.csv").string();
  PassLearningAgent agent(options, 8);
  std::mt19937_64 rng(5);
  const WorldView v = sampleView(200);
  feed(agent, 190, 199, NearestToBall::Us);
  const ActionChoice choice = agent.choosePass(v, rng);
  const auto report = feed(agent, 200, 215, NearestToBall::Them);
  ASSERT_TRUE(report && report->learned);

  std::ifstream options_in(dir.path() / "decisions" / "options" / "mf_8.csv");
  std::string line;
  ASSERT_TRUE(std::getline(options_in, line));
  EXPECT_EQ(line, DecisionLog::kOptionsHeader);
  const auto actions = actionsOf(v);
  const std::array<int, 4> receivers{6, 9, 11, 8};
  for (std::size_t i = 0; i < actions.size(); ++i) {
    ASSERT_TRUE(std::getline(options_in, line));
    const Vec2 target = i < v.teammates.size() ? v.teammates[i].position : v.self_position;
    const DecisionOption expected{receivers[i], target, 0.25, i == actionIndex(choice, v), actions[i]};
    EXPECT_EQ(line, DecisionLog::formatOptionRow(200, i, expected));
  }
  EXPECT_FALSE(std::getline(options_in, line));

  std::ifstream episodes_in(dir.path() / "decisions" / "episodes" / "mf_8.csv");
  ASSERT_TRUE(std::getline(episodes_in, line));
  EXPECT_EQ(line, EpisodeLog::kHeader);
  ASSERT_TRUE(std::getline(episodes_in, line));
  const EpisodeLogRow row = EpisodeLog::parseRow(line);
  EXPECT_EQ(row.begin, report->episode.begin);
  EXPECT_EQ(row.end, report->episode.end);
  EXPECT_DOUBLE_EQ(row.reward, report->reward);
  EXPECT_EQ(row.decisions, 1u);
}

TEST(PassLearningAgent, AMalformedWeightsFileStopsTheStart) {
  TempDir dir;
  const LearningOptions options = optionsIn(dir, PolicyMode::Learn);
  std::filesystem::create_directories(options.weights_dir);
  std::ofstream(weightsPath(options.weights_dir, 8)) << "passgrad-weights 1\nunum 8\nweights 1 2\n";
  EXPECT_THROW(PassLearningAgent(options, 8), WeightsFileError);
  LearningOptions bad = optionsIn(dir, PolicyMode::Random);
  bad.temperature = 0;
  EXPECT_THROW(PassLearningAgent(bad, 8), LearningOptionsError);
}

}  // namespace
}  // namespace pg::learning
