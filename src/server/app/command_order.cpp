#include "server/app/command_order.h"

#include <numeric>
#include <utility>

namespace pg::server {

std::optional<CommandOrder> parseCommandOrder(std::string_view text) {
  if (text == "shuffled") return CommandOrder::Shuffled;
  if (text == "sides") return CommandOrder::Sides;
  return std::nullopt;
}

std::string_view toString(CommandOrder order) { return order == CommandOrder::Sides ? "sides" : "shuffled"; }

ExecutionOrder::ExecutionOrder(CommandOrder order, std::uint64_t seed) : order_(order), rng_(seed) {}

std::uint64_t ExecutionOrder::uniformUpTo(std::uint64_t bound) {
  const std::uint64_t range = bound + 1;
  if (range == 0) return rng_();
  // The largest multiple of range that fits, so every residue is equally likely.
  const std::uint64_t limit = std::mt19937_64::max() - std::mt19937_64::max() % range;
  std::uint64_t x = rng_();
  while (x >= limit) x = rng_();
  return x % range;
}

const std::vector<int>& ExecutionOrder::next(int n) {
  slots_.resize(static_cast<std::size_t>(n < 0 ? 0 : n));
  std::iota(slots_.begin(), slots_.end(), 0);
  if (order_ == CommandOrder::Shuffled) {
    // Fisher-Yates from the back.
    for (std::size_t i = slots_.size(); i > 1; --i) {
      const auto j = static_cast<std::size_t>(uniformUpTo(i - 1));
      std::swap(slots_[i - 1], slots_[j]);
    }
  }
  return slots_;
}

}  // namespace pg::server
