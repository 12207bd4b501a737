#include "learning/pass_learning_agent.h"

#include <stdexcept>
#include <vector>

namespace pg::learning {
namespace {

void validate(const LearningOptions& o) {
  if (!(o.temperature > 0.0) || !(o.greedy_temperature > 0.0))
    throw LearningOptionsError("temperatures must be > 0");
  if (!(o.learning_rate >= 0.0)) throw LearningOptionsError("learning_rate must be >= 0");
  if (!isRewardRule(o.reward)) throw LearningOptionsError("unknown reward '" + o.reward + "'");
}

// The ball is dead between periods: a waiting episode can no longer lead to a goal (goal_reward.cpp).
bool isPeriodBreak(PlayMode mode) {
  return mode == PlayMode::BeforeKickOff || mode == PlayMode::FirstHalfOver || mode == PlayMode::TimeOver;
}

// A waiting rule holds only the episodes whose reward later play can change: one ended by a goal has
// its first goal already, one ended by a period break or the game's end can have none.
bool endsPlay(EpisodeEnd reason) { return reason != EpisodeEnd::OpponentKeeps && reason != EpisodeEnd::RefereeAward; }

// Learn starts from zero weights when the midfielder has no file yet (method.md: initial w = 0).
// Greedy evaluates learned weights, so a missing file is an error there rather than a silent
// random-pass team. Random never touches the weights file (w is fixed at 0).
WeightsRecord initialRecord(const LearningOptions& options, int unum) {
  WeightsRecord fresh{unum, Weights{}, 0, 0, {}};
  if (options.policy == PolicyMode::Random) return fresh;
  const auto path = weightsPath(options.weights_dir, unum);
  auto loaded = loadWeights(path, unum);
  if (loaded) return *loaded;
  if (options.policy == PolicyMode::Greedy)
    throw WeightsFileError("greedy policy needs learned weights, but " + path.string() + " does not exist");
  return fresh;
}

}  // namespace

PassLearningAgent::PassLearningAgent(const LearningOptions& options, int self_unum)
    : options_((validate(options), options)),
      self_unum_(self_unum),
      record_(initialRecord(options, self_unum)),
      learner_(record_.weights, options.learning_rate, options.reward_baseline,
               RecentRewards(record_.recent_rewards)),
      reward_(makeRewardRule(options.reward)) {
  if (const auto log_path = episodeLogPath(options_, self_unum_); !log_path.empty())
    log_ = std::make_unique<EpisodeLog>(log_path);
  if (const auto path = decisionLogPath(options_, self_unum_); !path.empty()) {
    decisions_log_ = std::make_unique<DecisionLog>(path);
    game_episodes_log_ = std::make_unique<EpisodeLog>(decisionEpisodesLogPath(path));
  }
}

PassLearningAgent::~PassLearningAgent() = default;

double PassLearningAgent::temperature() const {
  return options_.policy == PolicyMode::Greedy ? options_.greedy_temperature : options_.temperature;
}

ActionChoice PassLearningAgent::choosePass(const WorldView& view, std::mt19937_64& rng) {
  std::vector<Vec2> opponents;
  opponents.reserve(view.opponents.size());
  for (const SeenPlayer& o : view.opponents) opponents.push_back(o.position);

  // Actions: the view's teammates in order, then self (dribble) last.
  std::vector<HeuristicValues> actions;
  actions.reserve(view.teammates.size() + 1);
  for (const SeenPlayer& t : view.teammates)
    actions.push_back(evaluateHeuristics(view.self_position, PassCandidate{false, t.position, t.last_seen_cycle},
                                         opponents, view.current_cycle));
  actions.push_back(evaluateHeuristics(view.self_position, PassCandidate{true, view.self_position, view.current_cycle},
                                       opponents, view.current_cycle));

  const Weights w = options_.policy == PolicyMode::Random ? Weights{} : learner_.weights();
  const double t = temperature();
  const std::vector<double> pi = boltzmannProbabilities(actions, w, t);
  const std::size_t chosen = sampleAction(pi, rng);
  // Every mode records the decision so the log counts decisions; only learn mode applies updates.
  learner_.recordDecision(view.current_cycle, eligibility(actions, pi, chosen, t));

  ActionChoice choice;
  choice.probability = pi[chosen];
  if (chosen == view.teammates.size()) {
    choice.dribble = true;
    choice.receiver_unum = view.self_unum;
    choice.target = view.self_position;
  } else {
    choice.teammate_index = chosen;
    choice.receiver_unum = view.teammates[chosen].unum;
    choice.target = view.teammates[chosen].position;
  }
  if (decisions_log_) {
    DecisionLogRow row{view.current_cycle, actions.size(), choice.dribble, choice.receiver_unum,
                       view.self_position, choice.target, choice.probability, actions[chosen]};
    row.all_options.reserve(actions.size());
    for (std::size_t i = 0; i < actions.size(); ++i) {
      const bool self = i == view.teammates.size();
      row.all_options.push_back({self ? std::optional<int>(view.self_unum) : view.teammates[i].unum,
                                 self ? view.self_position : view.teammates[i].position, pi[i], i == chosen,
                                 actions[i]});
    }
    decisions_log_->append(row);
  }
  return choice;
}

std::vector<EpisodeReport> PassLearningAgent::observe(const PossessionObservation& observation) {
  const PossessionUpdate update = tracker_.observe(observation);
  std::vector<EpisodeReport> reports;
  const bool period_break = observation.play_mode != last_mode_ && isPeriodBreak(observation.play_mode);
  last_mode_ = observation.play_mode;
  std::optional<GoalEvent> goal;
  if (update.goal) goal = GoalEvent{*update.goal, observation.cycle};
  // The waiting episodes ended before anything this cycle ended, so they are settled first.
  if (!waiting_.empty()) settleWaiting(observation.cycle, goal, period_break, reports);
  if (update.ended && update.ended->team == Team::Us) finish(*update.ended, reports);
  // Decisions before a newly begun episode (of either team) belong to no episode of ours any more:
  // they were made in a run of ours that never lasted more than five cycles.
  if (update.began) learner_.discardUpTo(update.began->begin - 1);
  return reports;
}

std::optional<EpisodeReport> PassLearningAgent::observeCycle(const PossessionObservation& observation) {
  std::vector<EpisodeReport> reports = observe(observation);
  if (reports.empty()) return std::nullopt;
  return reports.front();
}

std::vector<EpisodeReport> PassLearningAgent::endGameReports(int cycle) {
  std::vector<EpisodeReport> reports;
  if (game_ended_) return reports;
  game_ended_ = true;
  settleWaiting(cycle, std::nullopt, true, reports);
  if (const auto open = tracker_.close(cycle, EpisodeEnd::GameEnd); open && open->team == Team::Us)
    finish(*open, reports);
  if (options_.policy == PolicyMode::Learn) {
    ++record_.games_learned;
    save();
  }
  return reports;
}

std::optional<EpisodeReport> PassLearningAgent::endGame(int cycle) {
  const std::size_t waiting = waiting_.size();
  std::vector<EpisodeReport> reports = endGameReports(cycle);
  if (reports.size() <= waiting) return std::nullopt;  // no episode of ours was open
  return reports.back();
}

void PassLearningAgent::finish(const Episode& episode, std::vector<EpisodeReport>& reports) {
  ClosedEpisode closed = learner_.closeEpisode(episode.begin, episode.end);
  if (reward_->waitCycles() > 0 && !endsPlay(episode.reason) && episode.length() > 0) {
    waiting_.push_back({episode, std::move(closed)});
    return;
  }
  reports.push_back(settle(episode, closed, std::nullopt));
}

void PassLearningAgent::settleWaiting(int cycle, const std::optional<GoalEvent>& goal, bool period_break,
                                      std::vector<EpisodeReport>& reports) {
  // Oldest first, so that updates are applied in the order the episodes ended.
  std::vector<WaitingEpisode> still;
  for (WaitingEpisode& w : waiting_) {
    const bool expired = cycle - w.episode.end > reward_->waitCycles();
    if (goal || period_break || expired)
      reports.push_back(settle(w.episode, w.closed, goal));
    else
      still.push_back(std::move(w));
  }
  waiting_ = std::move(still);
}

EpisodeReport PassLearningAgent::settle(const Episode& episode, const ClosedEpisode& closed,
                                        const std::optional<GoalEvent>& goal) {
  const bool learn = options_.policy == PolicyMode::Learn;
  EpisodeFacts facts{episode, goal};
  if (!facts.first_goal_after && episode.reason == EpisodeEnd::Goal && episode.scored_by)
    facts.first_goal_after = GoalEvent{*episode.scored_by, episode.end};
  EpisodeUpdateResult result;
  if (episode.length() > 0) {
    std::vector<double> rewards;
    rewards.reserve(closed.decisions.size());
    for (const RecordedDecision& d : closed.decisions) rewards.push_back(reward_->decisionReward(facts, d.cycle));
    result = learner_.learnFrom(closed, rewards, episodeReward(*reward_, facts, rewards), learn);
  } else {
    result.decisions = closed.decisions.size();  // L <= 0: not learned from (the learner's guard)
  }
  EpisodeReport report{episode, result.decisions, result.applied, result.reward, result.baseline,
                       learner_.weights()};
  if (episode.length() <= 0) return report;  // not learned from, not logged (r undefined)
  if (log_) log_->append(episode.begin, episode.end, result.reward, result.decisions, learner_.weights());
  if (game_episodes_log_)
    game_episodes_log_->append(episode.begin, episode.end, result.reward, result.decisions, learner_.weights());
  if (result.applied) {
    record_.weights = learner_.weights();
    record_.recent_rewards = learner_.recentRewards().oldestFirst();
    ++record_.episodes_learned;
    ++episodes_since_save_;
    if (options_.save_every_episodes > 0 && episodes_since_save_ >= options_.save_every_episodes) save();
  }
  return report;
}

void PassLearningAgent::save() {
  if (options_.policy != PolicyMode::Learn) return;
  record_.weights = learner_.weights();
  record_.recent_rewards = learner_.recentRewards().oldestFirst();
  saveWeights(weightsPath(options_.weights_dir, self_unum_), record_);
  episodes_since_save_ = 0;
}

}  // namespace pg::learning
