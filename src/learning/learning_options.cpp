#include "learning/learning_options.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "learning/reward_rule.h"

namespace pg::learning {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

double positiveNumber(std::string_view name, std::string_view value, bool allow_zero) {
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (ec != std::errc() || ptr != value.data() + value.size() || !std::isfinite(x))
    throw LearningOptionsError(std::string(name) + ": not a number: '" + std::string(value) + "'");
  if (allow_zero ? x < 0.0 : x <= 0.0)
    throw LearningOptionsError(std::string(name) + (allow_zero ? " must be >= 0" : " must be > 0") + ", got " +
                               std::string(value));
  return x;
}

}  // namespace

std::string_view toString(PolicyMode mode) {
  switch (mode) {
    case PolicyMode::Learn: return "learn";
    case PolicyMode::Greedy: return "greedy";
    case PolicyMode::Random: return "random";
  }
  return "learn";
}

PolicyMode parsePolicyMode(std::string_view text) {
  for (PolicyMode m : {PolicyMode::Learn, PolicyMode::Greedy, PolicyMode::Random})
    if (toString(m) == text) return m;
  throw LearningOptionsError("policy must be learn, greedy or random, got '" + std::string(text) + "'");
}

std::string_view toString(RewardBaseline baseline) {
  switch (baseline) {
    case RewardBaseline::None: return "none";
    case RewardBaseline::RunningMean: return "running_mean";
  }
  return "none";
}

RewardBaseline parseRewardBaseline(std::string_view text) {
  for (RewardBaseline b : {RewardBaseline::None, RewardBaseline::RunningMean})
    if (toString(b) == text) return b;
  throw LearningOptionsError("reward_baseline must be none or running_mean, got '" + std::string(text) + "'");
}

void applyLearningOption(LearningOptions& options, std::string_view name, std::string_view value) {
  if (name == "policy") {
    options.policy = parsePolicyMode(value);
  } else if (name == "weights_dir") {
    if (value.empty()) throw LearningOptionsError("weights_dir must not be empty");
    options.weights_dir = std::string(value);
  } else if (name == "temperature") {
    options.temperature = positiveNumber(name, value, false);
  } else if (name == "greedy_temperature") {
    options.greedy_temperature = positiveNumber(name, value, false);
  } else if (name == "learning_rate") {
    options.learning_rate = positiveNumber(name, value, true);
  } else if (name == "reward_baseline") {
    options.reward_baseline = parseRewardBaseline(value);
  } else if (name == "reward") {
    if (!isRewardRule(value)) {
      std::string known;
      for (const std::string& rule : rewardRuleNames()) known += (known.empty() ? "" : ", ") + rule;
      throw LearningOptionsError("reward must be one of " + known + ", got '" + std::string(value) + "'");
    }
    options.reward = std::string(value);
  } else if (name == "episode_log") {
    options.episode_log = std::string(value);
  } else if (name == "decision_log") {
    options.decision_log = std::string(value);
  } else if (name == "save_every_episodes") {
    std::size_t n = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || ptr != value.data() + value.size())
      throw LearningOptionsError("save_every_episodes: not a non-negative integer: '" + std::string(value) + "'");
    options.save_every_episodes = n;
  } else {
    throw LearningOptionsError("unknown learning option '" + std::string(name) + "'");
  }
}

LearningOptions parseLearningConf(std::string_view text, std::string_view source, LearningOptions base) {
  std::istringstream in{std::string(text)};
  int line_no = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    std::string_view line = raw;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::string where = std::string(source) + ":" + std::to_string(line_no) + ": ";
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) throw LearningOptionsError(where + "expected 'name = value'");
    const std::string_view name = trim(line.substr(0, eq));
    const std::string_view value = trim(line.substr(eq + 1));
    if (name.empty()) throw LearningOptionsError(where + "missing option name before '='");
    try {
      applyLearningOption(base, name, value);
    } catch (const LearningOptionsError& e) {
      throw LearningOptionsError(where + e.what());
    }
  }
  return base;
}

LearningOptions loadLearningConf(const std::filesystem::path& path, LearningOptions base) {
  std::ifstream in(path);
  if (!in) throw LearningOptionsError("cannot read learning conf " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parseLearningConf(text.str(), path.string(), std::move(base));
}

// The default log sits next to the weights, so only the learn mode writes it: a random-pass or greedy
// team started with the same weights dir must not append its episodes to the learner's curve.
namespace {

std::string withUnum(std::string pattern, int unum) {
  const std::string key = "{unum}";
  for (auto at = pattern.find(key); at != std::string::npos; at = pattern.find(key))
    pattern.replace(at, key.size(), std::to_string(unum));
  return pattern;
}

}  // namespace

std::filesystem::path episodeLogPath(const LearningOptions& options, int unum) {
  if (options.episode_log == "none") return {};
  if (options.episode_log.empty() && options.policy != PolicyMode::Learn) return {};
  return withUnum(options.episode_log.empty() ? (options.weights_dir / "midfielder_{unum}_episodes.csv").string()
                                              : options.episode_log,
                  unum);
}

std::filesystem::path decisionLogPath(const LearningOptions& options, int unum) {
  if (options.decision_log.empty() || options.decision_log == "none") return {};
  return withUnum(options.decision_log, unum);
}

}  // namespace pg::learning
