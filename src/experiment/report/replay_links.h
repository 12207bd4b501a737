#pragma once
// table1.md's line of links to the replay pages (experiment ... --html) of the first evaluation game
// of each N, so a reader can watch what a row's policy does.
#include <filesystem>
#include <string>
#include <vector>

namespace pg::experiment {

// "Replays ...: [N = 0](eval/0/games/eval_001/game.html) · ..." for the N whose page exists, paths
// relative to the run folder; empty when there is none.
std::string replayLinksMarkdown(const std::filesystem::path& run, const std::vector<int>& checkpoints);

}  // namespace pg::experiment
