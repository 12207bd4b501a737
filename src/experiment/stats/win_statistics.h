#pragma once
// Statistics for a series of games: the Wilson score interval of a win rate and exact binomial tests.
namespace pg::experiment {

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// Wilson score interval for `successes` out of `trials` at the normal quantile z (1.96 = 95 %).
// trials == 0 gives the uninformative [0, 1].
Interval wilsonInterval(int successes, int trials, double z = 1.959963984540054);

// P(X = k) for X ~ Binomial(n, p), computed in log space so large n cannot overflow.
double binomialProbability(int k, int n, double p);

// One-sided exact p-value P(X >= k) for X ~ Binomial(n, p): how likely at least k wins are when each
// game is won with probability p. This is the test "more wins than the reference rate".
double binomialUpperTail(int k, int n, double p);

// Two-sided exact p-value (the rule of R's binom.test): the total probability of every outcome that
// is no more likely than the observed one.
double binomialTwoSided(int k, int n, double p);

}  // namespace pg::experiment
