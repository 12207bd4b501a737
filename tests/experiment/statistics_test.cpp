// Win-rate statistics against published values and hand computations.
#include <gtest/gtest.h>

#include <stdexcept>

#include "experiment/stats/win_statistics.h"

namespace pg::experiment {
namespace {

// Newcombe (1998), "Two-sided confidence intervals for the single proportion", Table I, method 3
// (Wilson score interval without continuity correction), four decimals.
TEST(WilsonInterval, MatchesNewcombeTable) {
  struct Case {
    int k, n;
    double low, high;
  };
  for (const Case c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                       Case{1, 29, 0.0061, 0.1718}}) {
    const Interval i = wilsonInterval(c.k, c.n);
    EXPECT_NEAR(i.low, c.low, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(i.high, c.high, 5e-5) << c.k << "/" << c.n;
  }
}

TEST(WilsonInterval, IsSymmetricAroundOneHalfAndClipped) {
  const Interval half = wilsonInterval(5, 10);
  EXPECT_NEAR(half.low + half.high, 1.0, 1e-12);
  EXPECT_NEAR(half.low, 0.2366, 5e-5);
  const Interval all = wilsonInterval(30, 30);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_GT(all.low, 0.88);
  const Interval none = wilsonInterval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TEST(WilsonInterval, RejectsImpossibleCounts) {
  EXPECT_THROW(wilsonInterval(11, 10), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(-1, 10), std::invalid_argument);
}

TEST(Binomial, UpperTailByHand) {
  // P(X >= 8), X ~ B(10, 1/2) = (C(10,8) + C(10,9) + C(10,10)) / 2^10 = 56 / 1024.
  EXPECT_NEAR(binomialUpperTail(8, 10, 0.5), 56.0 / 1024.0, 1e-12);
  // P(X >= 0) = 1 and P(X >= n) = p^n.
  EXPECT_NEAR(binomialUpperTail(0, 30, 0.3), 1.0, 1e-12);
  EXPECT_NEAR(binomialUpperTail(3, 3, 0.2), 0.008, 1e-12);
  // The paper's N = 5 wins (22 of 30) against its own N = 0 rate 14/30, summed exactly with fractions.
  EXPECT_NEAR(binomialUpperTail(22, 30, 14.0 / 30.0), 0.0028060462420121056, 1e-12);
}

TEST(Binomial, DegenerateRates) {
  EXPECT_EQ(binomialUpperTail(1, 10, 0.0), 0.0);
  EXPECT_EQ(binomialUpperTail(0, 10, 0.0), 1.0);
  EXPECT_EQ(binomialUpperTail(10, 10, 1.0), 1.0);
  EXPECT_EQ(binomialProbability(9, 10, 1.0), 0.0);
}

TEST(Binomial, TwoSidedMatchesRBinomTest) {
  // R: binom.test(c(682, 243), p = 3/4) gives p-value = 0.3825 (its manual's example).
  EXPECT_NEAR(binomialTwoSided(682, 925, 0.75), 0.3825, 5e-5);
  // R: binom.test(7, 20) gives p-value = 0.2632.
  EXPECT_NEAR(binomialTwoSided(7, 20, 0.5), 0.2632, 5e-5);
  EXPECT_NEAR(binomialTwoSided(10, 20, 0.5), 1.0, 1e-9);
}

TEST(Binomial, RejectsBadArguments) {
  EXPECT_THROW(binomialUpperTail(4, 3, 0.5), std::invalid_argument);
  EXPECT_THROW(binomialUpperTail(1, 3, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace pg::experiment
