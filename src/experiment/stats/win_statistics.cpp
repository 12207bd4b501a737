#include "experiment/stats/win_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pg::experiment {
namespace {

void checkBinomialArguments(int k, int n, double p) {
  if (n < 0 || k < 0 || k > n) throw std::invalid_argument("binomial: need 0 <= k <= n");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("binomial: p must lie in [0, 1]");
}

}  // namespace

Interval wilsonInterval(int successes, int trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials)
    throw std::invalid_argument("wilsonInterval: need 0 <= successes <= trials");
  if (trials == 0) return {0.0, 1.0};
  const double n = trials;
  const double phat = successes / n;
  const double z2 = z * z;
  const double centre = (phat + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(phat * (1.0 - phat) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double binomialProbability(int k, int n, double p) {
  checkBinomialArguments(k, n, p);
  // The degenerate rates would put log(0) into the sum; their distribution is a point mass.
  if (p == 0.0) return k == 0 ? 1.0 : 0.0;
  if (p == 1.0) return k == n ? 1.0 : 0.0;
  const double log_choose = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
  return std::exp(log_choose + k * std::log(p) + (n - k) * std::log1p(-p));
}

double binomialUpperTail(int k, int n, double p) {
  checkBinomialArguments(k, n, p);
  double tail = 0.0;
  for (int i = k; i <= n; ++i) tail += binomialProbability(i, n, p);
  return std::min(1.0, tail);
}

double binomialTwoSided(int k, int n, double p) {
  checkBinomialArguments(k, n, p);
  const double observed = binomialProbability(k, n, p);
  // Relative slack so that outcomes exactly as likely as the observed one count despite rounding.
  const double limit = observed * (1.0 + 1e-7);
  double total = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double probability = binomialProbability(i, n, p);
    if (probability <= limit) total += probability;
  }
  return std::min(1.0, total);
}

}  // namespace pg::experiment
