#pragma once
// `experiment ablation`: which property of the base team decides whether the learned pass policy wins.
// Every variant (ablation_variants.h) learns for a few games against its own random-pass team, then
// is evaluated at N = 0 (random against random) and N = the checkpoint, all on the variant's profile.
// Resumable like the other series: each variant's folder is a learning run with its evaluations.
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include "experiment/run/port_allocator.h"
#include "experiment/series/series_settings.h"

namespace pg::experiment {

struct AblationConfig {
  std::filesystem::path out;             // runs/NAME
  std::string profile_name = "uva2003";  // the profile under study
  std::filesystem::path profile_file;
  std::string other_name = "passgrad";   // where flipped settings take their values from
  std::filesystem::path other_file;
  int games_learn = 10;
  int games_eval = 30;
  int checkpoint = 10;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string reward;  // the reward rule of every variant's learners; empty: the player's default
  GameSettings game;  // its profile is replaced by each variant's
};

// <out>/variants/<id>/ of a variant.
std::filesystem::path variantFolder(const std::filesystem::path& out, const std::string& id);

// Plays what is missing, then writes ablation.md and ablation.csv; returns the files written.
std::vector<std::filesystem::path> runAblation(const AblationConfig& config, PortAllocator& ports, std::ostream& log);

}  // namespace pg::experiment
