#pragma once
// Checks of option values that several commands share. Each fails with the message the user reads,
// naming the option, so that a check made by two commands reads the same in both.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pg::experiment::cli {

// A bad option value; parseCommandLine turns it into a UsageError with the command's usage line.
struct ParseFailure {
  std::string message;
};

// "OPTION must be at least 1".
void requirePositive(int value, const char* option);

// An option whose 0 stands for "not given" (a temperature): the value above 0, nullopt for 0 (and
// NaN), "OPTION must be positive" below 0.
std::optional<double> positiveIfGiven(double value, const char* option);

// The learners' reward rule (learning option `reward`); empty means the player's default.
void requireRewardRule(const std::string& reward);

// The learners' REINFORCE baseline (--reward-baseline); empty means the player's default.
void requireRewardBaseline(const std::string& baseline);

// --checkpoints: increasing non-negative numbers like 0,5,10.
std::vector<int> checkpointsOrFail(const std::string& text);

// No checkpoint after the last of `games` (the option named `games_option`) learning games.
void requireCheckpointsWithin(const std::vector<int>& checkpoints, int games, const char* games_option);

// --seeds: distinct positive numbers like 1,2,3.
std::vector<int> seedsOrFail(const std::string& text);

// --eval-game of a --part evaluation: a game of the series, 1..games (the option `games_option`).
void requireGameWithin(int game, int games, const char* games_option);

// A conf file found by name or path (profilePath, eraPath), its std::runtime_error as a ParseFailure.
using ConfFileLookup = std::filesystem::path (*)(const std::string&, const std::filesystem::path&);
std::filesystem::path confFileOrFail(ConfFileLookup lookup, const std::string& name_or_file,
                                     const std::filesystem::path& root);

}  // namespace pg::experiment::cli
