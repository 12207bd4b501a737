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

ExecutionOrder::ExecutionOrder(CommandOrder order, std::uint64_t seed) : order_(order), seed_(seed) {}

namespace {

// SplitMix64: a small, well-mixed generator whose every output is specified (std::shuffle and
// std::uniform_int_distribution are implementation-defined, so their orders would differ between
// standard libraries).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t operator()() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, bound] by rejection.
  std::uint64_t upTo(std::uint64_t bound) {
    const std::uint64_t range = bound + 1;
    const std::uint64_t limit = ~std::uint64_t{0} - ~std::uint64_t{0} % range;
    std::uint64_t x = (*this)();
    while (x >= limit) x = (*this)();
    return x % range;
  }
};

}  // namespace

const std::vector<int>& ExecutionOrder::forCycle(int n, int time, int stoppage) {
  slots_.resize(static_cast<std::size_t>(n < 0 ? 0 : n));
  std::iota(slots_.begin(), slots_.end(), 0);
  if (order_ != CommandOrder::Shuffled) return slots_;
  // The cycle's own stream: the seed, then the time and the stoppage count, each mixed in.
  SplitMix64 mix{seed_};
  const std::uint64_t cycle =
      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(time)) << 32) | static_cast<std::uint32_t>(stoppage);
  SplitMix64 rng{mix() ^ cycle};
  rng.state = rng();
  for (std::size_t i = slots_.size(); i > 1; --i) {  // Fisher-Yates from the back
    const auto j = static_cast<std::size_t>(rng.upTo(i - 1));
    std::swap(slots_[i - 1], slots_[j]);
  }
  return slots_;
}

}  // namespace pg::server
