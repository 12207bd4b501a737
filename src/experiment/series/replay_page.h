#pragma once
// The replay page of a series game (--html): game.html beside its .rcg[.gz], written by
// scripts/view.sh with the game's decisions/ drawn on the field (src/viewer).
#include <filesystem>

namespace pg::experiment {

struct GameSettings;

inline constexpr const char* kReplayPageName = "game.html";

// Runs scripts/view.sh (in settings.working_dir) on the game log of `game_dir`; its messages go to
// game_dir/view.log, which is removed when empty. A failure loses nothing (the log stays) and is
// returned as false.
bool writeReplayPage(const GameSettings& settings, const std::filesystem::path& game_dir);

}  // namespace pg::experiment
