#pragma once
// The Boltzmann policy over pass actions (paper eq. 1 and 3): E(a) = -sum_j w_j U_j(a),
// pi(a) = exp(-E(a)/T) / sum_x exp(-E(x)/T), computed with the maximum subtracted so that huge w/T
// can neither overflow nor divide by zero.
#include <array>
#include <cstddef>
#include <random>
#include <span>
#include <vector>

#include "learning/heuristics.h"

namespace pg::learning {

using Weights = std::array<double, kHeuristicCount>;  // w1..w5

// sum_j w_j U_j(a) = -E(a).
double score(const Weights& w, const HeuristicValues& u);

// pi over the actions; throws std::invalid_argument for an empty action set, T <= 0 or non-finite T.
// Exactly tied maxima get equal probability, so a very low T is argmax with ties shared.
std::vector<double> boltzmannProbabilities(std::span<const HeuristicValues> actions, const Weights& w,
                                           double temperature);

// Draws an index from `probabilities` with the caller's seeded generator (one uniform draw).
std::size_t sampleAction(std::span<const double> probabilities, std::mt19937_64& rng);

// Characteristic eligibility of the chosen action (paper eq. 6 before summing over t):
// e_j = (U_j(a) - sum_x U_j(x) pi(x)) / T, which is d ln pi(a) / d w_j.
Weights eligibility(std::span<const HeuristicValues> actions, std::span<const double> probabilities,
                    std::size_t chosen, double temperature);

}  // namespace pg::learning
