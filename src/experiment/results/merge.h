#pragma once
// Merging result CSVs of games played elsewhere (cluster jobs) into one series file.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/results/game_record.h"

namespace pg::experiment {

// All rows of the inputs (each with `header`), sorted by game. The same game twice with identical
// rows counts once; with different rows it is an error (std::runtime_error naming the game).
std::vector<GameRecord> mergeResults(const std::vector<std::filesystem::path>& inputs, const std::string& header);

// header + rows, written atomically.
void writeResults(const std::filesystem::path& file, const std::string& header, const std::vector<GameRecord>& rows);

}  // namespace pg::experiment
