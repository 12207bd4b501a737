#pragma once
// The optional reward baseline of REINFORCE: with `running_mean` the update uses r - b instead of r,
// b the mean reward of the midfielder's last kRewardWindowSize learned episodes *before* the current
// one. b then depends only on past episodes, never on the current episode's actions, so
// E[(r - b) e] = E[r e] - E[b] E[e] = E[r e] (E[e] = 0 for the Boltzmann eligibility): the expected
// update is unchanged, while the large constant part of r = -1/L (always negative) no longer pushes
// every chosen action down, which lowers the update's variance. `none` is the paper's rule (eq. 6).
#include <cstddef>
#include <deque>
#include <span>
#include <string_view>
#include <vector>

namespace pg::learning {

enum class RewardBaseline { None, RunningMean };

inline constexpr std::size_t kRewardWindowSize = 50;

// The rewards of the last (up to) kRewardWindowSize learned episodes, oldest first.
class RecentRewards {
 public:
  RecentRewards() = default;
  // Throws std::invalid_argument for more than kRewardWindowSize values or a non-finite one.
  explicit RecentRewards(std::span<const double> oldest_first);

  // Appends r; beyond kRewardWindowSize values the oldest is dropped.
  void add(double reward);
  // The mean of the stored rewards; 0 when there is none yet (the first episode learns from r).
  double mean() const;

  std::size_t size() const { return rewards_.size(); }
  std::vector<double> oldestFirst() const { return {rewards_.begin(), rewards_.end()}; }

 private:
  std::deque<double> rewards_;
};

}  // namespace pg::learning
