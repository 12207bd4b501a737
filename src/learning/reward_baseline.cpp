#include "learning/reward_baseline.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pg::learning {

RecentRewards::RecentRewards(std::span<const double> oldest_first) {
  if (oldest_first.size() > kRewardWindowSize)
    throw std::invalid_argument("at most " + std::to_string(kRewardWindowSize) + " recent rewards, got " +
                                std::to_string(oldest_first.size()));
  for (double r : oldest_first) {
    if (!std::isfinite(r)) throw std::invalid_argument("a recent reward is not a finite number");
    rewards_.push_back(r);
  }
}

void RecentRewards::add(double reward) {
  rewards_.push_back(reward);
  if (rewards_.size() > kRewardWindowSize) rewards_.pop_front();
}

// Summed afresh (oldest first) rather than kept as a running sum, so that b is exactly the mean of
// the stored values however long the run, with no drift from adding and subtracting.
double RecentRewards::mean() const {
  if (rewards_.empty()) return 0.0;
  double sum = 0.0;
  for (double r : rewards_) sum += r;
  return sum / static_cast<double>(rewards_.size());
}

}  // namespace pg::learning
