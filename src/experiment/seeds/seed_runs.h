#pragma once
// `table1 --seeds 1,2,3`: independent learning runs, each a complete table1 run folder OUT/seed_S
// (learning, its evaluations, its own table1.md and figures), and a combined report over them
// (seeds_report.h). Seed S plays with the base seed seedBase(S): seed 1 is the default table1's base
// 1, and the others are a million apart, so that no two seeds share a game seed (with bases 1, 2, 3
// learning game 2 of seed 1 would have the seed of game 1 of seed 2, and the random-against-random
// N = 0 games would repeat each other). One seed's run is `table1 --out OUT/seed_S --seed BASE`.
#include <cstdint>
#include <filesystem>

namespace pg::experiment {

// The games of a series take seeds base + k (learning) and base + 100000 + k (evaluation), k < 100000.
inline constexpr std::uint64_t kSeedStride = 1000000;

inline std::uint64_t seedBase(int seed) { return 1 + static_cast<std::uint64_t>(seed - 1) * kSeedStride; }

inline std::filesystem::path seedFolder(const std::filesystem::path& out, int seed) {
  return out / ("seed_" + std::to_string(seed));
}

}  // namespace pg::experiment
