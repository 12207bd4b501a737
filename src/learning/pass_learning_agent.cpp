#include "learning/pass_learning_agent.h"

#include <stdexcept>
#include <vector>

namespace pg::learning {
namespace {

void validate(const LearningOptions& o) {
  if (!(o.temperature > 0.0) || !(o.greedy_temperature > 0.0))
    throw LearningOptionsError("temperatures must be > 0");
  if (!(o.learning_rate >= 0.0)) throw LearningOptionsError("learning_rate must be >= 0");
}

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
               RecentRewards(record_.recent_rewards)) {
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

std::optional<EpisodeReport> PassLearningAgent::observeCycle(const PossessionObservation& observation) {
  const PossessionUpdate update = tracker_.observe(observation);
  std::optional<EpisodeReport> report;
  if (update.ended && update.ended->team == Team::Us) report = finish(*update.ended);
  // Decisions before a newly begun episode (of either team) belong to no episode of ours any more:
  // they were made in a run of ours that never lasted more than five cycles.
  if (update.began) learner_.discardUpTo(update.began->begin - 1);
  return report;
}

std::optional<EpisodeReport> PassLearningAgent::endGame(int cycle) {
  if (game_ended_) return std::nullopt;
  game_ended_ = true;
  std::optional<EpisodeReport> report;
  if (const auto open = tracker_.close(cycle, EpisodeEnd::GameEnd); open && open->team == Team::Us)
    report = finish(*open);
  if (options_.policy == PolicyMode::Learn) {
    ++record_.games_learned;
    save();
  }
  return report;
}

std::optional<EpisodeReport> PassLearningAgent::finish(const Episode& episode) {
  const bool learn = options_.policy == PolicyMode::Learn;
  const EpisodeUpdateResult result = learner_.finishEpisode(episode.begin, episode.end, learn);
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
