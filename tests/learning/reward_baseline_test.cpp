// The running-mean reward baseline: its window, the update eps * (r - b) * sum e with b from the
// previous (up to 50) learned episodes, and on a synthetic bandit the same expected update as the
// paper's rule with a lower variance.
#include "learning/reward_baseline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "learning/reinforce_learner.h"

namespace pg::learning {
namespace {

// The mean of the last min(n, 50) values of `rewards`, computed independently of RecentRewards.
double meanOfLast50(const std::vector<double>& rewards) {
  const std::size_t n = std::min<std::size_t>(rewards.size(), 50);
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = rewards.size() - n; i < rewards.size(); ++i) sum += rewards[i];
  return sum / static_cast<double>(n);
}

TEST(RewardBaseline, TheWindowKeepsTheLast50RewardsOldestFirst) {
  RecentRewards window;
  EXPECT_EQ(window.size(), 0u);
  EXPECT_EQ(window.mean(), 0.0);
  std::vector<double> all;
  for (int k = 1; k <= 57; ++k) {
    const double r = -1.0 / (5 + k % 13);
    window.add(r);
    all.push_back(r);
    EXPECT_EQ(window.size(), std::min<std::size_t>(all.size(), 50)) << k;
    EXPECT_DOUBLE_EQ(window.mean(), meanOfLast50(all)) << k;
  }
  const std::vector<double> last50(all.end() - 50, all.end());
  EXPECT_EQ(window.oldestFirst(), last50);  // the first seven were dropped, in order
  EXPECT_EQ(RecentRewards(last50).oldestFirst(), last50);
  EXPECT_THROW(RecentRewards(std::vector<double>(51, -0.1)), std::invalid_argument);
  EXPECT_THROW(RecentRewards(std::vector<double>{-0.1, std::numeric_limits<double>::quiet_NaN()}),
               std::invalid_argument);
}

// 60 episodes of one or two decisions: each update is eps * (r - b) * sum_t e(t) with b the mean of
// the rewards of the episodes before it (0 for the first, then up to the last 50).
TEST(RewardBaseline, RunningMeanUpdateUsesTheMeanOfThePrevious50Rewards) {
  const double eps = 0.1;
  ReinforceLearner learner(Weights{}, eps, RewardBaseline::RunningMean);
  std::vector<double> past;
  Weights expected_w{};
  int cycle = 0;
  for (int k = 0; k < 60; ++k) {
    const Weights e1{0.3 - 0.01 * k, -0.2, 0.05 * (k % 4), 1.0, -0.5};
    const Weights e2{0.1, 0.4, -0.3, 0.02 * k, 0.0};
    learner.recordDecision(cycle + 1, e1);
    if (k % 3 == 0) learner.recordDecision(cycle + 2, e2);
    const int length = 6 + (k * 7) % 37;
    const auto result = learner.finishEpisode(cycle, cycle + length);
    const double r = -1.0 / length;
    const double b = meanOfLast50(past);
    ASSERT_TRUE(result.applied) << k;
    EXPECT_DOUBLE_EQ(result.reward, r) << k;
    EXPECT_DOUBLE_EQ(result.baseline, b) << k;
    if (k == 0) {
      EXPECT_EQ(result.baseline, 0.0);
    }
    for (std::size_t j = 0; j < kHeuristicCount; ++j) {
      const double sum_e = e1[j] + (k % 3 == 0 ? e2[j] : 0.0);
      EXPECT_NEAR(result.delta[j], eps * (r - b) * sum_e, 1e-15) << k << " " << j;
      expected_w[j] += eps * (r - b) * sum_e;
    }
    past.push_back(r);
    cycle += length + 1;
  }
  // After 60 episodes b no longer contains the first ten rewards; with all 60 it would differ.
  EXPECT_NE(meanOfLast50(past), std::accumulate(past.begin(), past.end(), 0.0) / 60.0);
  EXPECT_EQ(learner.recentRewards().oldestFirst(), std::vector<double>(past.end() - 50, past.end()));
  for (std::size_t j = 0; j < kHeuristicCount; ++j) EXPECT_NEAR(learner.weights()[j], expected_w[j], 1e-13);
}

TEST(RewardBaseline, OnlyLearnedEpisodesEnterTheWindowAndNoneIgnoresIt) {
  const std::vector<double> carried{-0.5, -0.25};  // from the weights file
  ReinforceLearner learner(Weights{}, 1.0, RewardBaseline::RunningMean, RecentRewards(carried));
  learner.finishEpisode(0, 10);  // no decision: no update, not in the window
  learner.recordDecision(12, Weights{1, 0, 0, 0, 0});
  learner.finishEpisode(12, 12);  // L = 0: no update
  learner.recordDecision(14, Weights{1, 0, 0, 0, 0});
  learner.finishEpisode(13, 20, /*learn=*/false);  // greedy/random: no update
  EXPECT_EQ(learner.recentRewards().oldestFirst(), carried);
  learner.recordDecision(22, Weights{2, 0, 0, 0, 0});
  const auto result = learner.finishEpisode(21, 41);  // r = -0.05, b = -0.375 from the carried window
  EXPECT_DOUBLE_EQ(result.baseline, -0.375);
  EXPECT_DOUBLE_EQ(result.delta[0], (-0.05 + 0.375) * 2);
  EXPECT_EQ(learner.recentRewards().oldestFirst(), (std::vector<double>{-0.5, -0.25, -0.05}));

  // none: the paper's update r * sum e whatever the window holds; the window is still kept.
  ReinforceLearner plain(Weights{}, 1.0, RewardBaseline::None, RecentRewards(carried));
  plain.recordDecision(22, Weights{2, 0, 0, 0, 0});
  const auto p = plain.finishEpisode(21, 41);
  EXPECT_EQ(p.baseline, 0.0);
  EXPECT_DOUBLE_EQ(p.delta[0], -0.05 * 2);
  EXPECT_EQ(plain.recentRewards().oldestFirst(), (std::vector<double>{-0.5, -0.25, -0.05}));
}

// A one-state bandit at fixed weights: four actions with fixed U vectors, T = 10, and for action a an
// episode length L uniform in [lo_a, hi_a], r = -1/L (always negative: a large constant offset next to
// the differences between actions). Each of `draws` seeded draws feeds the same decision and episode
// to a learner with `none` and one with `running_mean`; their updates (delta) are compared with the
// exact expected update g = eps * sum_a pi(a) E[r | a] e(a).
struct BanditComparison {
  Weights g{};                      // exact expected update
  Weights z_plain{}, z_baseline{};  // (mean delta - g) / standard error of the mean
  Weights z_difference{};           // mean (delta_baseline - delta_plain) / its standard error
  Weights var_plain{}, var_baseline{};
  double resolved = 0.0;            // the largest |g_j| / standard error of the baseline mean
};

BanditComparison compareOnABandit(std::uint64_t seed, int draws) {
  const std::vector<HeuristicValues> actions{{9, 8, 7, 6, 9}, {4, 8, 5, 6, 5}, {6, 3, 7, 4, 5}, {2, 6, 9, 1, 3}};
  const std::vector<std::pair<int, int>> lengths{{20, 40}, {10, 30}, {5, 15}, {8, 40}};
  const Weights w{0.2, -0.1, 0.1, 0.3, 0.0};
  const double t = 10.0, eps = 0.1;
  const std::vector<double> pi = boltzmannProbabilities(actions, w, t);

  BanditComparison out;
  for (std::size_t a = 0; a < actions.size(); ++a) {
    double mean_r = 0.0;
    for (int l = lengths[a].first; l <= lengths[a].second; ++l) mean_r -= 1.0 / l;
    mean_r /= lengths[a].second - lengths[a].first + 1;
    const Weights e = eligibility(actions, pi, a, t);
    for (std::size_t j = 0; j < kHeuristicCount; ++j) out.g[j] += eps * pi[a] * mean_r * e[j];
  }

  ReinforceLearner plain(Weights{}, eps, RewardBaseline::None);
  ReinforceLearner baseline(Weights{}, eps, RewardBaseline::RunningMean);
  std::mt19937_64 rng(seed);
  Weights sum_p{}, sum_b{}, sum_d{}, sq_p{}, sq_b{}, sq_d{};
  int cycle = 0;
  for (int i = 0; i < draws; ++i) {
    const std::size_t a = sampleAction(pi, rng);
    const int length = std::uniform_int_distribution<int>(lengths[a].first, lengths[a].second)(rng);
    const Weights e = eligibility(actions, pi, a, t);
    plain.recordDecision(cycle + 1, e);
    baseline.recordDecision(cycle + 1, e);
    const Weights dp = plain.finishEpisode(cycle, cycle + length).delta;
    const Weights db = baseline.finishEpisode(cycle, cycle + length).delta;
    for (std::size_t j = 0; j < kHeuristicCount; ++j) {
      const double d = db[j] - dp[j];
      sum_p[j] += dp[j];
      sq_p[j] += dp[j] * dp[j];
      sum_b[j] += db[j];
      sq_b[j] += db[j] * db[j];
      sum_d[j] += d;
      sq_d[j] += d * d;
    }
    cycle += length + 1;
  }
  const double n = draws;
  auto variance = [n](double s, double sq) { return (sq - s * s / n) / (n - 1); };
  for (std::size_t j = 0; j < kHeuristicCount; ++j) {
    out.var_plain[j] = variance(sum_p[j], sq_p[j]);
    out.var_baseline[j] = variance(sum_b[j], sq_b[j]);
    const double se_b = std::sqrt(out.var_baseline[j] / n);
    out.z_plain[j] = (sum_p[j] / n - out.g[j]) / std::sqrt(out.var_plain[j] / n);
    out.z_baseline[j] = (sum_b[j] / n - out.g[j]) / se_b;
    out.z_difference[j] = (sum_d[j] / n) / std::sqrt(variance(sum_d[j], sq_d[j]) / n);
    out.resolved = std::max(out.resolved, std::abs(out.g[j]) / se_b);
  }
  return out;
}

// Tolerance: 4 standard errors per component. Both update sequences have the conditional mean g
// given the past (b_t is fixed by earlier draws and E[e] = 0), so delta_t - g is a martingale
// difference: the draws are uncorrelated and the standard error of the mean is sd / sqrt(N). The same
// holds for the paired difference -eps * b_t * e_t (mean 0). A 4-sigma bound fails by chance with
// p ~ 6e-5 per check. With 20 000 draws g stands far outside the error bars (largest |g| ~ 87
// standard errors), so the means are really compared, not just both near 0. Measured once over seeds
// 1..200 (same setup): summed variance ratio 0.271..0.283, every component's ratio below 0.40, every
// |z| below 3.7; the asserted 0.5 leaves a wide margin.
TEST(RewardBaseline, OnABanditTheExpectedUpdateIsUnchangedAndItsVarianceLower) {
  const BanditComparison c = compareOnABandit(20261217, 20000);
  double var_plain = 0.0, var_baseline = 0.0;
  for (std::size_t j = 0; j < kHeuristicCount; ++j) {
    EXPECT_LE(std::abs(c.z_plain[j]), 4.0) << "none, w" << j + 1;
    EXPECT_LE(std::abs(c.z_baseline[j]), 4.0) << "running_mean, w" << j + 1;
    EXPECT_LE(std::abs(c.z_difference[j]), 4.0) << "paired difference, w" << j + 1;
    EXPECT_LT(c.var_baseline[j], 0.5 * c.var_plain[j]) << "w" << j + 1;
    var_plain += c.var_plain[j];
    var_baseline += c.var_baseline[j];
    std::cout << "bandit w" << j + 1 << ": g = " << c.g[j] << ", z none = " << c.z_plain[j]
              << ", z running_mean = " << c.z_baseline[j] << ", z difference = " << c.z_difference[j]
              << ", variance ratio = " << c.var_baseline[j] / c.var_plain[j] << "\n";
  }
  EXPECT_GT(c.resolved, 10.0);
  const double ratio = var_baseline / var_plain;
  std::cout << "bandit: summed variance of the update, running_mean / none = " << ratio
            << ", largest |g| / standard error = " << c.resolved << "\n";
  EXPECT_LT(ratio, 0.5);
}

// With the baseline REINFORCE still learns the better action of the eq. 6 bandit.
TEST(RewardBaseline, RunningMeanStillLearnsTheBetterActionOfABandit) {
  const std::vector<HeuristicValues> actions{{9, 8, 7, 6, 9}, {4, 8, 7, 6, 5}, {6, 3, 7, 6, 5}};
  const double t = 10.0;
  ReinforceLearner learner(Weights{}, 0.1, RewardBaseline::RunningMean);
  std::mt19937_64 rng(99);
  int cycle = 0;
  for (int episode = 0; episode < 8000; ++episode) {
    const auto p = boltzmannProbabilities(actions, learner.weights(), t);
    const std::size_t a = sampleAction(p, rng);
    learner.recordDecision(cycle + 1, eligibility(actions, p, a, t));
    const int length = a == 0 ? 40 : 8;
    learner.finishEpisode(cycle, cycle + length);
    cycle += length + 1;
  }
  EXPECT_GT(boltzmannProbabilities(actions, learner.weights(), t)[0], 0.9);
}

}  // namespace
}  // namespace pg::learning
