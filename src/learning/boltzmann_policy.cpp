#include "learning/boltzmann_policy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pg::learning {

double score(const Weights& w, const HeuristicValues& u) {
  double s = 0.0;
  for (std::size_t j = 0; j < kHeuristicCount; ++j) s += w[j] * u[j];
  return s;
}

std::vector<double> boltzmannProbabilities(std::span<const HeuristicValues> actions, const Weights& w,
                                           double temperature) {
  if (actions.empty()) throw std::invalid_argument("Boltzmann policy: empty action set");
  if (!std::isfinite(temperature) || temperature <= 0.0)
    throw std::invalid_argument("Boltzmann policy: temperature must be finite and > 0");
  std::vector<double> p(actions.size());
  for (std::size_t i = 0; i < actions.size(); ++i) p[i] = score(w, actions[i]);
  for (double s : p)
    if (!std::isfinite(s)) throw std::invalid_argument("Boltzmann policy: non-finite score (check weights)");
  // Subtracting the maximum score makes every exponent <= 0 and the best one exactly exp(0) = 1, so
  // the sum is >= 1 whatever w/T: no overflow, no 0/0. The difference is taken before the division
  // by T, so exact ties stay exact ties at any T.
  const double best = *std::max_element(p.begin(), p.end());
  double sum = 0.0;
  for (double& v : p) {
    v = std::exp((v - best) / temperature);
    sum += v;
  }
  for (double& v : p) v /= sum;
  return p;
}

std::size_t sampleAction(std::span<const double> probabilities, std::mt19937_64& rng) {
  if (probabilities.empty()) throw std::invalid_argument("sampleAction: no probabilities");
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double u = uniform(rng);
  double cumulative = 0.0;
  for (std::size_t i = 0; i < probabilities.size(); ++i) {
    cumulative += probabilities[i];
    if (u < cumulative) return i;
  }
  // Rounding left the cumulative sum a hair below u: take the last action with non-zero probability.
  for (std::size_t i = probabilities.size(); i-- > 0;)
    if (probabilities[i] > 0.0) return i;
  return probabilities.size() - 1;
}

Weights eligibility(std::span<const HeuristicValues> actions, std::span<const double> probabilities,
                    std::size_t chosen, double temperature) {
  if (chosen >= actions.size() || probabilities.size() != actions.size())
    throw std::invalid_argument("eligibility: chosen action or probabilities do not match the actions");
  Weights e{};
  for (std::size_t j = 0; j < kHeuristicCount; ++j) {
    double expected = 0.0;
    for (std::size_t x = 0; x < actions.size(); ++x) expected += actions[x][j] * probabilities[x];
    e[j] = (actions[chosen][j] - expected) / temperature;
  }
  return e;
}

}  // namespace pg::learning
