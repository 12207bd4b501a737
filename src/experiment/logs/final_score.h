#pragma once
// The final score of a game, read from the server's game log (.rcg) or its RESULT line.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace pg::experiment {

struct FinalScore {
  std::string left_team;
  std::string right_team;
  int left_score = 0;
  int right_score = 0;
  int cycle = 0;  // last simulation cycle the log shows (0 when unknown)
};

// "(team TIME LEFT RIGHT LSCORE RSCORE [penalty fields...])" -> score; nullopt for anything else.
std::optional<FinalScore> parseTeamRecord(std::string_view line);

// The last (team ...) record of a text .rcg (ULG4..6; plain or gzipped), with the cycle of its last
// (show ...) frame.
// nullopt when the file cannot be read, is not a text game log, or has no team record.
std::optional<FinalScore> readFinalScoreFromRcg(const std::filesystem::path& rcg);

// The last "FINAL <last show cycle> (team ...)" line of our server's standard output: what
// readFinalScoreFromRcg would read from the end of its game log, printed so that nobody has to
// decompress the log for it.
std::optional<FinalScore> findFinalLine(std::string_view server_output);

// The last "RESULT <left> <lscore> <rscore> <right>" line in the server's standard output.
std::optional<FinalScore> findResultLine(std::string_view server_output);

// The newest finished .rcg or .rcg.gz in a directory (the real server names it after the teams and
// the score when the game ends; "incomplete.rcg[.gz]" is a game that did not end).
std::optional<std::filesystem::path> findGameLog(const std::filesystem::path& dir);

}  // namespace pg::experiment
