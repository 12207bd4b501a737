// The Boltzmann policy: a distribution at any w/T, ties, sampling, and e_j = d ln pi / d w_j.
#include "learning/boltzmann_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace pg::learning {
namespace {

// A random passer's situation on the field, evaluated with the real heuristics.
std::vector<HeuristicValues> randomState(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34.0, 34.0);
  std::uniform_int_distribution<int> count(0, 10), age(0, 130);
  const Vec2 passer{x(rng), y(rng)};
  std::vector<Vec2> opponents;
  for (int i = count(rng); i > 0; --i) opponents.push_back({x(rng), y(rng)});
  std::vector<HeuristicValues> actions;
  for (int i = count(rng); i > 0; --i)
    actions.push_back(evaluateHeuristics(passer, PassCandidate{false, Vec2{x(rng), y(rng)}, 1000 - age(rng)},
                                         opponents, 1000));
  actions.push_back(evaluateHeuristics(passer, PassCandidate{true, passer, 1000}, opponents, 1000));
  return actions;
}

Weights randomWeights(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> w(-scale, scale);
  return {w(rng), w(rng), w(rng), w(rng), w(rng)};
}

double logPi(const std::vector<HeuristicValues>& actions, const Weights& w, double t, std::size_t a) {
  // Straight from eq. 1 and 3 (no shortcuts shared with the implementation), safe for these magnitudes.
  double sum = 0.0;
  for (const auto& u : actions) sum += std::exp(score(w, u) / t);
  return score(w, actions[a]) / t - std::log(sum);
}

TEST(BoltzmannPolicy, ProbabilitiesFormADistribution) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const auto actions = randomState(rng);
    const auto p = boltzmannProbabilities(actions, randomWeights(rng, 3.0), trial % 2 ? 10.0 : 0.5);
    ASSERT_EQ(p.size(), actions.size());
    for (double v : p) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
    EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-12);
  }
}

TEST(BoltzmannPolicy, ZeroWeightsChooseUniformly) {
  std::mt19937_64 rng(3);
  const auto actions = randomState(rng);
  for (double v : boltzmannProbabilities(actions, Weights{}, 10.0))
    EXPECT_DOUBLE_EQ(v, 1.0 / static_cast<double>(actions.size()));
}

TEST(BoltzmannPolicy, SurvivesHugeWeightsOverTinyTemperature) {
  const std::vector<HeuristicValues> actions{{10, 4, 3, 2, 9}, {9, 4, 3, 2, 9}, {2, 2, 0, 2, 0}};
  for (double t : {1e-300, 1e-100, 0.01, 1.0, 1e100}) {
    for (double scale : {1.0, 1e50, 1e100, 1e300}) {
      const auto p = boltzmannProbabilities(actions, Weights{scale, scale, scale, scale, scale}, t);
      double sum = 0.0;
      for (double v : p) {
        ASSERT_TRUE(std::isfinite(v)) << t << " " << scale;
        sum += v;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
      EXPECT_GE(p[0], p[1]);
      EXPECT_GE(p[1], p[2]);
    }
  }
  const auto sharp = boltzmannProbabilities(actions, Weights{1e6, 0, 0, 0, 0}, 1e-6);
  EXPECT_EQ(sharp[0], 1.0);
  EXPECT_EQ(sharp[1], 0.0);
}

TEST(BoltzmannPolicy, GreedyTemperatureIsArgmaxWithTiesSharedAndBrokenByTheGenerator) {
  const std::vector<HeuristicValues> actions{{5, 5, 5, 5, 5}, {8, 5, 5, 5, 5}, {8, 5, 5, 5, 5}, {7.9, 5, 5, 5, 5}};
  const Weights w{1, 1, 1, 1, 1};
  const auto p = boltzmannProbabilities(actions, w, 0.01);
  EXPECT_EQ(p[1], p[2]);  // an exact tie stays exact at any T
  EXPECT_NEAR(p[1], 0.5, 1e-4);
  EXPECT_LT(p[3], 1e-4);
  std::mt19937_64 rng(5);
  int picked[4] = {0, 0, 0, 0};
  for (int i = 0; i < 2000; ++i) ++picked[sampleAction(p, rng)];
  EXPECT_EQ(picked[0], 0);
  EXPECT_GT(picked[1], 850);
  EXPECT_GT(picked[2], 850);
}

TEST(BoltzmannPolicy, SamplingFollowsTheProbabilitiesAndTheSeed) {
  const std::vector<double> p{0.1, 0.6, 0.0, 0.3};
  std::mt19937_64 a(42), b(42);
  std::vector<int> counts(p.size(), 0);
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const std::size_t k = sampleAction(p, a);
    EXPECT_EQ(k, sampleAction(p, b));  // same seed, same draws
    ++counts[k];
  }
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(counts[k] / double(n), p[k], 0.01) << k;
  EXPECT_EQ(counts[2], 0);
}

TEST(BoltzmannPolicy, RejectsBadInput) {
  const std::vector<HeuristicValues> one{{1, 1, 1, 1, 1}};
  EXPECT_THROW(boltzmannProbabilities({}, Weights{}, 1.0), std::invalid_argument);
  EXPECT_THROW(boltzmannProbabilities(one, Weights{}, 0.0), std::invalid_argument);
  EXPECT_THROW(boltzmannProbabilities(one, Weights{}, -1.0), std::invalid_argument);
  EXPECT_THROW(boltzmannProbabilities(one, Weights{}, std::nan("")), std::invalid_argument);
  EXPECT_THROW(boltzmannProbabilities(one, Weights{std::nan(""), 0, 0, 0, 0}, 1.0), std::invalid_argument);
  std::mt19937_64 rng(1);
  EXPECT_THROW(sampleAction(std::vector<double>{}, rng), std::invalid_argument);
  EXPECT_THROW(eligibility(one, std::vector<double>{1.0}, 1, 1.0), std::invalid_argument);
}

TEST(Eligibility, EqualsTheNumericalDerivativeOfLogPi) {
  std::mt19937_64 rng(2024);
  const double h = 1e-5;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto actions = randomState(rng);
    const Weights w = randomWeights(rng, 1.0);
    const double t = (trial % 3 == 0) ? 10.0 : (trial % 3 == 1 ? 2.0 : 0.7);
    const auto p = boltzmannProbabilities(actions, w, t);
    const std::size_t chosen = sampleAction(p, rng);
    const Weights e = eligibility(actions, p, chosen, t);
    for (std::size_t j = 0; j < kHeuristicCount; ++j) {
      Weights plus = w, minus = w;
      plus[j] += h;
      minus[j] -= h;
      const double numeric = (logPi(actions, plus, t, chosen) - logPi(actions, minus, t, chosen)) / (2 * h);
      EXPECT_NEAR(e[j], numeric, 1e-6) << "trial " << trial << " j " << j;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1000);
}

TEST(Eligibility, OneActionHasNoGradient) {
  const std::vector<HeuristicValues> one{{3, 4, 5, 6, 7}};
  const auto p = boltzmannProbabilities(one, Weights{1, 2, 3, 4, 5}, 10.0);
  for (double v : eligibility(one, p, 0, 10.0)) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace pg::learning
